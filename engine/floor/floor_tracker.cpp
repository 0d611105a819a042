#include "engine/floor/floor_tracker.h"

#include "engine/core/error.h"
#include "engine/floor/plane_band.h"

namespace vkp {

FloorTracker::FloorTracker(FloorPlaneOptions options, double keep_ratio)
    : options_(options), keep_ratio_(keep_ratio) {
  require(keep_ratio > 0 && keep_ratio <= 1, "FloorTracker: keep_ratio must be in (0, 1], got " + std::to_string(keep_ratio));
}

bool FloorTracker::holds(const DepthSamples& samples) const {
  if (!current_ || samples.size() == 0) return false;
  const std::size_t on_plane = PlaneBand(samples, options_.band).count(current_->plane.coeffs);
  return static_cast<double>(on_plane) / samples.size() >= keep_ratio_ * current_->inlier_fraction();
}

std::optional<FloorPlaneEstimate> FloorTracker::update(const DepthFrame& frame) {
  const int step = grid_step_for(frame.width, frame.height, options_.target_samples);
  const DepthSamples samples = sample_depth_grid(frame, frame_camera(frame), step);
  reused_ = holds(samples);
  if (!reused_) current_ = estimate_floor_plane(samples, options_);
  return current_;
}

}  // namespace vkp
