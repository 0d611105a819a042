#include <vkpeople/geometry.hpp>

namespace vkp {

namespace {
Eigen::Vector2d distort(const Eigen::Vector2d& n, const Distortion& d) {
  const double x = n.x(), y = n.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  return {x * radial + 2 * d.p1 * x * y + d.p2 * (r2 + 2 * x * x),
          y * radial + d.p1 * (r2 + 2 * y * y) + 2 * d.p2 * x * y};
}
}  // namespace

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& p) const {
  if (!(p.z() > 0)) return std::nullopt;
  Eigen::Vector2d n(p.x() / p.z(), p.y() / p.z());
  if (dist_ && dist_->any()) n = distort(n, *dist_);
  return Eigen::Vector2d(k_.fx * n.x() + k_.cx, k_.fy * n.y() + k_.cy);
}

Eigen::Vector2d PinholeCamera::undistort_normalised(const Eigen::Vector2d& distorted) const {
  // Fixed-point iteration n = distorted - (distort(n) - n), as OpenCV's undistortPoints does;
  // converges for the mild lens distortion of depth sensors.
  Eigen::Vector2d n = distorted;
  for (int i = 0; i < 20; ++i) n = n - (distort(n, *dist_) - distorted);
  return n;
}

Eigen::Vector3d PinholeCamera::back_project(double u, double v, double depth) const {
  Eigen::Vector2d n((u - k_.cx) / k_.fx, (v - k_.cy) / k_.fy);
  if (dist_ && dist_->any()) n = undistort_normalised(n);
  return {n.x() * depth, n.y() * depth, depth};
}

}  // namespace vkp
