#include "engine/floor/floor_tracker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/error.h"
#include "engine/floor/plane_band.h"

namespace vkp {

FloorTracker::FloorTracker(FloorPlaneOptions options, double keep_ratio, MountTolerance mount)
    : options_(options), keep_ratio_(keep_ratio), mount_tolerance_(mount) {
  require(keep_ratio > 0 && keep_ratio <= 1, "FloorTracker: keep_ratio must be in (0, 1], got " + std::to_string(keep_ratio));
  require(mount.angle_deg > 0 && mount.height_m > 0, "FloorTracker: the mount tolerances must be positive");
}

void FloorTracker::seed(const FloorPlane& mount_plane) {
  require(std::abs(mount_plane.normal().norm() - 1) < 1e-6,
          "FloorTracker: the mount's floor normal must be unit length (camera_to_world.rotation not a rotation?)");
  mount_ = mount_plane;
}

void FloorTracker::reset() {
  current_.reset();
  mount_.reset();
}

bool FloorTracker::holds(const DepthSamples& samples) const {
  if (!current_ || samples.size() == 0) return false;
  const std::size_t on_plane = PlaneBand(samples, options_.band).count(current_->plane.coeffs);
  return static_cast<double>(on_plane) / samples.size() >= keep_ratio_ * current_->inlier_fraction();
}

bool FloorTracker::agrees_with_mount(const FloorPlane& plane) const {
  if (!mount_) return true;
  const double cos_angle = std::clamp(plane.normal().dot(mount_->normal()), -1.0, 1.0);
  const double angle_deg = std::acos(cos_angle) * 180.0 / std::numbers::pi;
  return angle_deg <= mount_tolerance_.angle_deg &&
         std::abs(plane.camera_height() - mount_->camera_height()) <= mount_tolerance_.height_m;
}

std::optional<TrackedFloor> FloorTracker::update(const DepthFrame& frame) {
  const int step = grid_step_for(frame.width, frame.height, options_.target_samples);
  const DepthSamples samples = sample_depth_grid(frame, frame_camera(frame), step);
  if (holds(samples)) return TrackedFloor{current_->plane, FloorOrigin::Reused};
  const std::optional<FloorPlaneEstimate> found = estimate_floor_plane(samples, options_);
  if (found && agrees_with_mount(found->plane)) {
    current_ = found;
    return TrackedFloor{found->plane, FloorOrigin::Estimated};
  }
  if (current_) return TrackedFloor{current_->plane, FloorOrigin::Kept};
  if (mount_) return TrackedFloor{*mount_, FloorOrigin::Mount};
  return std::nullopt;
}

}  // namespace vkp
