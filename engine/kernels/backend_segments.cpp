// Argument checks of seed 002's segmentation kernels (floor cut, segment cut-out), shared by both
// backends.
#include <cmath>

#include "engine/core/error.h"
#include "engine/kernels/backend.h"
#include "engine/kernels/backend_checks.h"

namespace vkp {

using checks::check_image_shape;
using checks::require_bytes;

void Backend::disparity_floor_cut(const Buffer& disparity, const DisparityFloorCutParams& params, Buffer& out) {
  require_frame("disparity_floor_cut");
  check_image_shape(params.image, "disparity_floor_cut");
  for (const float v : {params.gx, params.gy, params.g0, params.fx_baseline_16, params.height_rhs})
    require(std::isfinite(v), "disparity_floor_cut params: every coefficient must be finite");
  require(params.fx_baseline_16 > 0, "disparity_floor_cut params.fx_baseline_16: must be positive");
  const size_t bytes = disparity_bytes(params.image.pixels());
  require_bytes(disparity, bytes, "disparity_floor_cut disparity");
  require_bytes(out, bytes, "disparity_floor_cut out");
  require(&out != &disparity, "disparity_floor_cut: out must be a buffer of its own");
  run_disparity_floor_cut(disparity, params, out);
}

void Backend::disparity_segment_cut(const Buffer& disparity, const Buffer& segments,
                                    const DisparitySegmentCutParams& params, Buffer& labels, Buffer& rest) {
  require_frame("disparity_segment_cut");
  check_image_shape(params.image, "disparity_segment_cut");
  require(params.segments >= 0 && params.segments <= kMaxSegmentBoxes,
          "disparity_segment_cut segments: must be 0.." + std::to_string(kMaxSegmentBoxes) + ", got " +
              std::to_string(params.segments));
  const size_t bytes = disparity_bytes(params.image.pixels());
  require_bytes(disparity, bytes, "disparity_segment_cut disparity");
  require_bytes(segments, static_cast<size_t>(params.segments) * sizeof(SegmentBox), "disparity_segment_cut segments");
  require_bytes(labels, segment_label_bytes(params.image.pixels()), "disparity_segment_cut labels");
  require_bytes(rest, bytes, "disparity_segment_cut rest");
  require(&labels != &rest && &labels != &disparity && &labels != &segments && &rest != &disparity &&
              &rest != &segments,
          "disparity_segment_cut: labels and rest must be buffers of their own");
  run_disparity_segment_cut(disparity, segments, params, labels, rest);
}

}  // namespace vkp
