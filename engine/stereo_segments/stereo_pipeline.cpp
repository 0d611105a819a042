#include "engine/stereo_segments/stereo_pipeline.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/floor/floor_plane_estimator.h"

namespace vkp::seg {

namespace {

int search_range(const StereoRig& rig, double min_range_m) {
  const double d = rig.disparity_from_depth(min_range_m);
  return std::clamp(16 * static_cast<int>(std::ceil(d / 16)), 16, kMaxDisparities);
}

bool same_rig(const StereoRig& a, const StereoRig& b) {
  const Intrinsics &x = a.left.intrinsics(), &y = b.left.intrinsics();
  return x.fx == y.fx && x.fy == y.fy && x.cx == y.cx && x.cy == y.cy && x.width == y.width &&
         x.height == y.height && a.baseline_m == b.baseline_m;
}

}  // namespace

StereoSegmentsPipeline::StereoSegmentsPipeline(Backend& backend, std::optional<FloorPlane> fixed_floor,
                                               const PipelineOptions& options)
    : backend_(backend), fixed_floor_(std::move(fixed_floor)), options_(options) {
  require(options.min_range_m > 0, "PipelineOptions::min_range_m: must be positive");
}

void StereoSegmentsPipeline::reset() { found_floor_.reset(); }

void StereoSegmentsPipeline::prepare(const StereoRig& rig) {
  if (rig_ && same_rig(*rig_, rig)) return;
  const ImageShape shape{rig.left.width(), rig.left.height()};
  const int range = search_range(rig, options_.min_range_m);
  matcher_ = std::make_unique<BlockMatcher>(backend_, default_block_match_params(shape, range), true);
  SegmenterOptions o = options_.segmenter;
  o.max_disparity = range;
  o.verification.match_window = matcher_->params().block;
  segmenter_ = std::make_unique<StereoSegmenter>(backend_, rig, o);
  rig_ = rig;
}

std::optional<FloorPlane> StereoSegmentsPipeline::floor_for(const SensorFrame& frame, const DisparityMap& d,
                                                            const StereoRig& rig, FloorOrigin& origin) {
  if (fixed_floor_) return origin = FloorOrigin::Given, fixed_floor_;
  if (frame.camera.camera_to_world)
    return origin = FloorOrigin::Mount, floor_from_camera_to_world(*frame.camera.camera_to_world);
  if (std::optional<FloorPlane> f = floor_in_disparity(d, rig, frame.source)) {
    found_floor_ = f;
    return origin = FloorOrigin::Estimated, f;
  }
  origin = found_floor_ ? FloorOrigin::Kept : FloorOrigin::Missing;
  return found_floor_;
}

PipelineResult StereoSegmentsPipeline::run(const SensorFrame& frame) {
  require(frame.stereo.has_value(), frame.source + ": the frame has no stereo views");
  require(frame.camera.stereo.has_value(), frame.source + ": the frame's camera setup has no stereo rig (baseline)");
  const StereoRig& rig = *frame.camera.stereo;
  const StereoPair& views = *frame.stereo;
  require(views.left.shape == views.right.shape && views.left.shape.pixels() > 0,
          frame.source + ": the stereo views must be two non-empty images of one size");
  require(rig.left.width() == views.left.shape.width && rig.left.height() == views.left.shape.height,
          frame.source + ": the stereo rig's camera is not the size of the views");
  prepare(rig);
  const DisparityMap d = matcher_->compute(views.left, views.right);
  PipelineResult r;
  r.floor = floor_for(frame, d, rig, r.floor_origin);
  if (!r.floor) return r;
  r.frame = segmenter_->run(d, views.left, *r.floor);
  r.frame.kernel_times.insert(r.frame.kernel_times.begin(), matcher_->last_times().begin(),
                              matcher_->last_times().end());
  return r;
}

}  // namespace vkp::seg
