#include "engine/stereo/block_matcher.h"

#include <cstring>

#include "engine/core/error.h"
#include "engine/kernels/census.h"

namespace vkp {

BlockMatcher::BlockMatcher(Backend& backend, const BlockMatchParams& params, bool lr_check)
    : backend_(backend), params_(params), lr_check_(lr_check) {
  const size_t pixels = params.shape.pixels();
  const size_t view_bytes = params.cost == MatchCost::Sad ? gray_bytes(pixels) : census_bytes(pixels);
  left_ = backend.create_buffer(gray_bytes(pixels));
  right_ = backend.create_buffer(gray_bytes(pixels));
  left_view_ = backend.create_buffer(view_bytes);
  right_view_ = backend.create_buffer(view_bytes);
  left_map_ = backend.create_buffer(disparity_bytes(pixels));
  if (lr_check) {
    right_map_ = backend.create_buffer(disparity_bytes(pixels));
    checked_ = backend.create_buffer(disparity_bytes(pixels));
  }
}

void BlockMatcher::upload_image(Buffer& dst, const GrayImage& img, const char* what) {
  const ImageShape& s = params_.shape;
  require(img.shape == s && img.pixels.size() == s.pixels(),
          std::string("block matching: the ") + what + " is " + std::to_string(img.shape.width) + "x" +
              std::to_string(img.shape.height) + " but the matcher was made for " + std::to_string(s.width) + "x" +
              std::to_string(s.height));
  std::vector<uint8_t> padded(gray_bytes(s.pixels()), 0);
  std::memcpy(padded.data(), img.pixels.data(), img.pixels.size());
  backend_.upload(dst, padded.data(), padded.size());
}

DisparityMap BlockMatcher::compute(const GrayImage& left, const GrayImage& right, const GrayImage* mask) {
  const ImageShape& s = params_.shape;
  upload_image(*left_, left, "left view");
  upload_image(*right_, right, "right view");
  if (mask != nullptr) {
    if (!mask_) mask_ = backend_.create_buffer(gray_bytes(s.pixels()));
    upload_image(*mask_, *mask, "foreground mask");
  }
  Frame recording = backend_.begin_frame();
  if (params_.cost == MatchCost::Sad) {
    backend_.stereo_prefilter(*left_, *left_view_, s, params_.prefilter_cap);
    backend_.stereo_prefilter(*right_, *right_view_, s, params_.prefilter_cap);
  } else {
    backend_.census_transform(*left_, *left_view_, s);
    backend_.census_transform(*right_, *right_view_, s);
  }
  const Buffer* m = mask != nullptr ? mask_.get() : nullptr;
  backend_.block_match(*left_view_, *right_view_, m, *left_map_, params_);
  if (lr_check_) {
    // The right view's map over its whole frame: a left foreground pixel's match may fall on
    // right-view pixels that the left mask does not mark.
    BlockMatchParams rp = params_;
    rp.right_view = true;
    backend_.block_match(*left_view_, *right_view_, nullptr, *right_map_, rp);
    backend_.disparity_lr_check(*left_map_, *right_map_, *checked_, s);
  }
  times_ = recording.submit();
  DisparityMap out{s, std::vector<uint16_t>(disparity_bytes(s.pixels()) / 2)};
  backend_.download(lr_check_ ? *checked_ : *left_map_, out.values.data(), disparity_bytes(s.pixels()));
  out.values.resize(s.pixels());
  return out;
}

double BlockMatcher::last_device_ms() const {
  double ms = 0;
  for (const KernelTime& t : times_) ms += t.ms;
  return ms;
}

}  // namespace vkp
