// How far a depth reading strays from the surface, as a function of depth: what turns a fixed
// plane-fitting threshold into one that holds at 1 m and at 5 m alike.
#pragma once

namespace vkp {

// Axial (along-the-ray) standard deviation of a depth reading at depth z (m):
// sigma(z) = a + b (z - z0)^2, from Nguyen, Izadi & Lovell, "Modeling Kinect sensor noise for
// improved 3D reconstruction and tracking" (3DIMPVT 2012), measured on Kinect v1 for surfaces
// within about 60 deg of facing the sensor. Stereo depth also grows as z^2, so the same form with
// other coefficients describes a stereo head.
struct DepthNoiseModel {
  double a = 0.0012;  // m
  double b = 0.0019;  // 1/m
  double z0 = 0.4;    // m

  double sigma(double z) const { return a + b * (z - z0) * (z - z0); }
};

}  // namespace vkp
