// Argument checks of the block-matching family (engine/backend.h, "stereo: block matching,
// left-right check, disparity to depth"), shared by both backends.
#include <limits>
#include <string>

#include "engine/backend.h"
#include "engine/error.h"
#include "engine/stereo/census.h"

namespace vkp {

namespace {

void need_bytes(const Buffer& b, size_t bytes, const std::string& what) {
  require(bytes <= b.size(), what + ": needs " + std::to_string(bytes) + " bytes but the buffer holds " +
                                 std::to_string(b.size()));
}

// 16384 per side keeps pixels * 16 * kMaxDisparities within uint32 loop counters on the device.
void check_image(const ImageShape& s, const std::string& kernel) {
  require(s.width > 0 && s.height > 0 && s.width <= 16384 && s.height <= 16384,
          kernel + ": image size must be 1..16384 per side, got " + std::to_string(s.width) + "x" +
              std::to_string(s.height));
}

}  // namespace

void Backend::stereo_prefilter(const Buffer& image, Buffer& filtered, const ImageShape& shape, int cap) {
  require_frame("stereo_prefilter");
  check_image(shape, "stereo_prefilter");
  require(cap >= 1 && cap <= kMaxPrefilterCap,
          "stereo_prefilter: cap must be in 1.." + std::to_string(kMaxPrefilterCap) + ", got " + std::to_string(cap));
  need_bytes(image, gray_bytes(shape.pixels()), "stereo_prefilter image");
  need_bytes(filtered, gray_bytes(shape.pixels()), "stereo_prefilter output");
  run_stereo_prefilter(image, filtered, shape, cap);
}

void Backend::block_match(const Buffer& left, const Buffer& right, const Buffer* mask, Buffer& disparity,
                          const BlockMatchParams& p) {
  require_frame("block_match");
  check_image(p.shape, "block_match");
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
  need_bytes(left, view_bytes, "block_match left");
  need_bytes(right, view_bytes, "block_match right");
  if (mask != nullptr) need_bytes(*mask, gray_bytes(p.shape.pixels()), "block_match mask");
  need_bytes(disparity, disparity_bytes(p.shape.pixels()), "block_match disparity");
  run_block_match(left, right, mask, disparity, p);
}

void Backend::disparity_lr_check(const Buffer& left, const Buffer& right, Buffer& out, const ImageShape& shape,
                                 int max_diff16) {
  require_frame("disparity_lr_check");
  check_image(shape, "disparity_lr_check");
  require(max_diff16 >= 0, "disparity_lr_check: negative max difference");
  require(&out != &left && &out != &right, "disparity_lr_check: the output may not alias an input");
  const size_t bytes = disparity_bytes(shape.pixels());
  need_bytes(left, bytes, "disparity_lr_check left");
  need_bytes(right, bytes, "disparity_lr_check right");
  need_bytes(out, bytes, "disparity_lr_check output");
  run_disparity_lr_check(left, right, out, shape, max_diff16);
}

void Backend::disparity_to_depth(const Buffer& disparity, Buffer& depth, const DisparityToDepthParams& p) {
  require_frame("disparity_to_depth");
  check_image(p.shape, "disparity_to_depth");
  require(p.fx_baseline > 0 && p.fx_baseline < std::numeric_limits<float>::max() / 16,
          "disparity_to_depth: fx * baseline must be positive and finite, got " + std::to_string(p.fx_baseline));
  need_bytes(disparity, disparity_bytes(p.shape.pixels()), "disparity_to_depth disparity");
  need_bytes(depth, p.shape.pixels() * sizeof(float), "disparity_to_depth depth");
  run_disparity_to_depth(disparity, depth, p);
}

}  // namespace vkp
