#include "engine/rdsf/vote_position.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vkp::rdsf {

std::optional<double> measured_depth(const DepthFrame& frame, const ImageBox& box, double top_fraction,
                                     double window_depth, const VoteOptions& options) {
  const auto clamp_x = [&](double x) { return std::clamp(static_cast<int>(std::lround(x)), 0, frame.width); };
  const auto clamp_y = [&](double y) { return std::clamp(static_cast<int>(std::lround(y)), 0, frame.height); };
  const int x0 = clamp_x(box.u + box.w / 3), x1 = clamp_x(box.u + 2 * box.w / 3);
  const int y0 = clamp_y(box.v), y1 = clamp_y(box.v + box.h * top_fraction);
  // At most ~32 x 64 samples: a median needs no more, and a near window's strip is 20k pixels.
  const int sx = std::max(1, (x1 - x0) / 32), sy = std::max(1, (y1 - y0) / 64);
  std::vector<float> depths;
  for (int y = y0; y < y1; y += sy)
    for (int x = x0; x < x1; x += sx) {
      const float z = frame.at(x, y);
      if (z > 0 && std::isfinite(z) && std::abs(z - window_depth) <= options.search_m) depths.push_back(z);
    }
  if (depths.empty() || static_cast<int>(depths.size()) < options.min_pixels) return std::nullopt;
  const auto mid = depths.begin() + depths.size() / 2;
  std::nth_element(depths.begin(), mid, depths.end());
  return *mid;
}

Eigen::Vector3d floor_point_at_depth(const FloorPlane& ground, const Eigen::Vector3d& floor_point, double lift,
                                     double z) {
  // Along the floor ray p(s) = foot + s (floor_point - foot), the camera depth of p(s) + lift·n is
  // affine in s, so two evaluations give s exactly.
  const Eigen::Vector3d foot = -ground.camera_height() * ground.normal();
  const Eigen::Vector3d up = lift * ground.normal();
  const double z0 = (foot + up).z(), z1 = (floor_point + up).z();
  if (std::abs(z1 - z0) < 1e-9) return floor_point;
  const double s = (z - z0) / (z1 - z0);
  if (!(s > 0) || !std::isfinite(s)) return floor_point;  // at or behind the camera's foot
  return foot + s * (floor_point - foot);
}

}  // namespace vkp::rdsf
