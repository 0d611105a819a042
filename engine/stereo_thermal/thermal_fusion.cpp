#include "engine/stereo_thermal/thermal_fusion.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace vkp::fusion {

std::vector<SegmentPixel> segment_pixels(const seg::StereoSegment& s, const DisparityMap& d) {
  std::vector<SegmentPixel> out;
  for (const cv::Point& p : s.image_pixels()) {
    const uint16_t v = d.values[static_cast<size_t>(p.y) * d.shape.width + p.x];
    out.push_back({p.x, p.y, static_cast<float>(v) / static_cast<float>(kDisparityScale)});
  }
  return out;
}

FusionEvidence fuse_segment(std::span<const SegmentPixel> segment, const StereoRig& rig, const ThermalCamera& thermal,
                            std::span<const float> filtered, const FusionParams& params) {
  const PinholeCamera& cam = thermal.camera;
  const size_t pixels = static_cast<size_t>(cam.width()) * cam.height();
  require(filtered.size() == pixels, "fuse_segment: the filtered thermal image must be the thermal camera's size");
  // Each left pixel lands on one thermal pixel (the left view has the finer pixels here, 640 vs
  // 320 across); a thermal pixel counts once however many land on it.
  std::vector<uint8_t> covered(pixels, 0);
  std::vector<double> depths;
  FusionEvidence e;
  for (const SegmentPixel& p : segment) {
    if (!(p.disparity > 0)) continue;
    const Eigen::Vector3d left = rig.left.back_project(p.x, p.y, rig.depth_from_disparity(p.disparity));
    const Eigen::Vector3d t = thermal.to_thermal.apply(left);
    const std::optional<Eigen::Vector2d> px = cam.project(t);
    if (!px) continue;
    // Pixel centres sit on whole numbers (cx = (width - 1) / 2): pixel i spans [i - 0.5, i + 0.5).
    const long u = std::lround(px->x()), v = std::lround(px->y());
    if (u < 0 || v < 0 || u >= cam.width() || v >= cam.height()) continue;
    depths.push_back(t.z());
    const size_t i = static_cast<size_t>(v) * cam.width() + static_cast<size_t>(u);
    if (covered[i]) continue;
    covered[i] = 1;
    e.sp += 1;
    if (filtered[i] >= params.warm) e.sf += 1;
  }
  if (depths.empty()) return e;
  std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
  e.depth_m = depths[depths.size() / 2];
  // Eq. 65: St = k_w (k_t / x_t)^2 S_b.
  const double f = cam.intrinsics().fx / e.depth_m;
  e.st = f * f * params.person_area_m2;
  e.kept = e.coverage() >= params.eta1 && e.warmth() >= params.eta2;
  return e;
}

}  // namespace vkp::fusion
