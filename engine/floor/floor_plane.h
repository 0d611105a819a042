// The floor plane a·x + b·y + c·z + d = 0 in the camera frame, (a, b, c) the unit normal pointing
// up, so that a·x + b·y + c·z + d is a point's height above the floor and d is the camera's
// height (DESIGN.md; PCL writes the same plane with the opposite sign).
#pragma once
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace vkp {

struct FloorPlane {
  Eigen::Vector4d coeffs{0, -1, 0, 1};  // level camera 1 m above the floor: up is -y

  Eigen::Vector3d normal() const { return coeffs.head<3>(); }
  double height_of(const Eigen::Vector3d& p) const { return coeffs.head<3>().dot(p) + coeffs[3]; }
  double camera_height() const { return coeffs[3]; }
  // Angle between the optical axis and the floor: 0 for a level camera, positive looking down.
  double tilt_deg() const { return std::asin(std::clamp(coeffs[2], -1.0, 1.0)) * -180.0 / M_PI; }
  // The point of the floor below p (p moved along the normal).
  Eigen::Vector3d project(const Eigen::Vector3d& p) const { return p - height_of(p) * normal(); }
};

}  // namespace vkp
