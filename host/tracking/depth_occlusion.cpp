#include "host/tracking/depth_occlusion.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace vkp::tracking {

bool hidden_from(const DepthFrame& depth, const TrackFrame& frame, const Eigen::Vector2d& floor_point,
                 const OcclusionOptions& o) {
  require(depth.camera.has_value(), depth.source + ": the occlusion test needs the frame's intrinsics");
  const Eigen::Vector3d probe = frame.camera_to_track.inverse().apply(
      Eigen::Vector3d(floor_point.x(), floor_point.y(), o.probe_height_m));
  const auto px = PinholeCamera(*depth.camera).project(probe);
  if (!px) return true;  // behind the camera
  const int u = static_cast<int>(std::lround(px->x())), v = static_cast<int>(std::lround(px->y()));
  if (u < 0 || v < 0 || u >= depth.width || v >= depth.height) return true;
  int nearer = 0, read = 0;
  const int r = o.patch_px / 2;
  for (int y = std::max(0, v - r); y <= std::min(depth.height - 1, v + r); ++y)
    for (int x = std::max(0, u - r); x <= std::min(depth.width - 1, u + r); ++x) {
      const float z = depth.at(x, y);
      if (!(z > 0) || !std::isfinite(z)) continue;
      ++read;
      nearer += z < probe.z() - o.margin_m;
    }
  return read > 0 && 2 * nearer > read;
}

}  // namespace vkp::tracking
