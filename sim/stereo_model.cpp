#include "sim/stereo_model.h"

#include <algorithm>
#include <cmath>

namespace vkp::sim {

View right_view(const View& left, double baseline_m) {
  View r = left;
  r.camera_to_world.translation += left.camera_to_world.rotation.col(0) * baseline_m;
  return r;
}

cv::Mat true_disparity16(const GBuffer& left, double f, double baseline_m) {
  cv::Mat d(left.height, left.width, CV_16UC1, cv::Scalar(0));
  for (int v = 0; v < left.height; ++v) {
    auto* row = d.ptr<uint16_t>(v);
    for (int u = 0; u < left.width; ++u) {
      const float z = left.depth[left.index(u, v)];
      if (!(z > 0)) continue;
      row[u] = static_cast<uint16_t>(std::min(65535.0, std::round(16.0 * f * baseline_m / z)));
    }
  }
  return d;
}

}  // namespace vkp::sim
