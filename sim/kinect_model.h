// The Kinect v1 depth sensor (structured light, 640x480, f = 525 px). It measures the disparity
// d = f·b/z of its projected IR pattern against a reference, with sub-pixel steps of 1/8 px, so
//   depth noise   σ_z(z) = z²/(f·b) · sqrt(σ_d² + q²/12)   (grows with z squared)
//   depth steps   Δz(z) = z²/(f·b) · q                      (quantisation of d)
// (Khoshelham & Elberink 2012 model the same way). The projector sits b = 7.5 cm to the right of
// the IR camera, so surfaces it cannot light — the band left of every foreground edge — have no
// reading (shadow holes), and so do pixels beyond the range, at grazing incidence, and some
// pixels beside depth edges.
#pragma once
#include <random>
#include <vector>

#include "sim/renderer.h"

namespace vkp::sim {

struct KinectParams {
  double baseline_m = 0.075;         // projector to IR camera, along +x
  double disparity_sigma_px = 0.11;  // σ_d: gives σ_z ≈ 2.9 mm·z² (z in m) with f = 525
  double disparity_step_px = 0.125;  // q: 1/8-pixel sub-pixel resolution
  double min_range_m = 0.5;
  double max_range_m = 8.0;
  double min_cos_incidence = 0.17;   // no return beyond ~80° incidence
  double edge_jump = 0.05;           // relative depth step that counts as an edge
  double edge_dropout = 0.3;         // probability that a pixel beside an edge reads nothing
};

// σ_z at depth z for focal length f (m): the model above, for documentation and tests.
double kinect_depth_sigma(double z, double f, const KinectParams& p);

// Which pixels the projector cannot see: scanning each row from the right, a pixel is lit only
// when its projector column u - f·b/z lies left of every projector column to its right.
std::vector<uint8_t> projector_shadow(const GBuffer& g, double f, double baseline_m);

// Depth in metres (0 = no reading).
std::vector<float> kinect_depth(const GBuffer& g, double f, const KinectParams& p, std::mt19937_64& rng);

}  // namespace vkp::sim
