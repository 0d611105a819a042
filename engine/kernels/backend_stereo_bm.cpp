// Argument checks of the block-matching family (engine/kernels/backend.h, "stereo: block matching,
// left-right check, disparity to depth"), shared by both backends.
#include <limits>
#include <string>

#include "engine/kernels/backend.h"
#include "engine/kernels/backend_checks.h"
#include "engine/core/error.h"
#include "engine/kernels/census.h"

namespace vkp {

using checks::check_image_shape;
using checks::require_bytes;

void Backend::stereo_prefilter(const Buffer& image, Buffer& filtered, const ImageShape& shape, int cap) {
  require_frame("stereo_prefilter");
  check_image_shape(shape, "stereo_prefilter");
  require(cap >= 1 && cap <= kMaxPrefilterCap,
          "stereo_prefilter: cap must be in 1.." + std::to_string(kMaxPrefilterCap) + ", got " + std::to_string(cap));
  require_bytes(image, gray_bytes(shape.pixels()), "stereo_prefilter image");
  require_bytes(filtered, gray_bytes(shape.pixels()), "stereo_prefilter output");
  run_stereo_prefilter(image, filtered, shape, cap);
}

void Backend::block_match(const Buffer& left, const Buffer& right, const Buffer* mask, Buffer& disparity,
                          const BlockMatchParams& p) {
  require_frame("block_match");
  check_image_shape(p.shape, "block_match");
  require(p.max_disparity >= 1 && p.max_disparity <= kMaxDisparities,
          "block_match: max disparity must be in 1.." + std::to_string(kMaxDisparities) + ", got " +
              std::to_string(p.max_disparity));
  require(p.block >= 3 && p.block <= kMaxBlock && p.block % 2 == 1,
          "block_match: block must be odd and in 3.." + std::to_string(kMaxBlock) + ", got " + std::to_string(p.block));
  require(p.uniqueness_percent >= 0 && p.uniqueness_percent <= 100,
          "block_match: uniqueness must be in 0..100 percent, got " + std::to_string(p.uniqueness_percent));
  require(p.texture_threshold >= 0, "block_match: negative texture threshold");
  require(p.cost == MatchCost::Sad || p.texture_threshold == 0,
          "block_match: the texture threshold applies to the SAD cost only");
  require(p.cost != MatchCost::Sad || (p.prefilter_cap >= 1 && p.prefilter_cap <= kMaxPrefilterCap),
          "block_match: prefilter cap must be in 1.." + std::to_string(kMaxPrefilterCap));
  const size_t view_bytes = p.cost == MatchCost::Sad ? gray_bytes(p.shape.pixels()) : census_bytes(p.shape.pixels());
  require_bytes(left, view_bytes, "block_match left");
  require_bytes(right, view_bytes, "block_match right");
  if (mask != nullptr) require_bytes(*mask, gray_bytes(p.shape.pixels()), "block_match mask");
  require_bytes(disparity, disparity_bytes(p.shape.pixels()), "block_match disparity");
  run_block_match(left, right, mask, disparity, p);
}

void Backend::disparity_lr_check(const Buffer& left, const Buffer& right, Buffer& out, const ImageShape& shape,
                                 int max_diff16) {
  require_frame("disparity_lr_check");
  check_image_shape(shape, "disparity_lr_check");
  require(max_diff16 >= 0, "disparity_lr_check: negative max difference");
  require(&out != &left && &out != &right, "disparity_lr_check: the output may not alias an input");
  const size_t bytes = disparity_bytes(shape.pixels());
  require_bytes(left, bytes, "disparity_lr_check left");
  require_bytes(right, bytes, "disparity_lr_check right");
  require_bytes(out, bytes, "disparity_lr_check output");
  run_disparity_lr_check(left, right, out, shape, max_diff16);
}

void Backend::disparity_to_depth(const Buffer& disparity, Buffer& depth, const DisparityToDepthParams& p) {
  require_frame("disparity_to_depth");
  check_image_shape(p.shape, "disparity_to_depth");
  require(p.fx_baseline > 0 && p.fx_baseline < std::numeric_limits<float>::max() / 16,
          "disparity_to_depth: fx * baseline must be positive and finite, got " + std::to_string(p.fx_baseline));
  require_bytes(disparity, disparity_bytes(p.shape.pixels()), "disparity_to_depth disparity");
  require_bytes(depth, p.shape.pixels() * sizeof(float), "disparity_to_depth depth");
  run_disparity_to_depth(disparity, depth, p);
}

}  // namespace vkp
