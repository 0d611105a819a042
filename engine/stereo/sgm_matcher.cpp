#include "engine/stereo/sgm_matcher.h"

#include <string>

#include "engine/core/error.h"
#include "engine/kernels/census.h"

namespace vkp {

void SgmParams::validate() const {
  require(disparities >= 4 && disparities <= kSgmMaxDisparities && disparities % 4 == 0,
          "sgm: max disparity must be a multiple of 4 in [4, " + std::to_string(kSgmMaxDisparities) + "], got " +
              std::to_string(disparities));
  require(paths == 4 || paths == 8, "sgm: paths must be 4 or 8, got " + std::to_string(paths));
  require(p1 >= 0 && p1 <= p2 && p2 <= kSgmMaxP2, "sgm: penalties need 0 <= P1 <= P2 <= " +
                                                      std::to_string(kSgmMaxP2) + ", got P1 = " + std::to_string(p1) +
                                                      ", P2 = " + std::to_string(p2));
  require(uniqueness >= 0 && uniqueness <= 99,
          "sgm: uniqueness must be a percentage in [0, 99], got " + std::to_string(uniqueness));
  require(lr_max_diff16 >= 0, "sgm: left-right tolerance must not be negative, got " + std::to_string(lr_max_diff16));
}

SgmMatcher::SgmMatcher(Backend& backend, const ImageShape& shape, const SgmParams& params)
    : backend_(backend), shape_(shape), params_(params) {
  params_.validate();
  require(shape.width > 0 && shape.height > 0,
          "sgm: empty image " + std::to_string(shape.width) + "x" + std::to_string(shape.height));
  const size_t pixels = shape.pixels();
  for (int v = 0; v < 2; ++v) {
    image_[v] = backend_.create_buffer(gray_bytes(pixels));
    census_[v] = backend_.create_buffer(census_bytes(pixels));
    disparity_[v] = backend_.create_buffer(disparity_bytes(pixels));
  }
  cost_ = backend_.create_buffer(sgm_cost_bytes(pixels, params_.disparities));
  sum_ = backend_.create_buffer(sgm_sum_bytes(pixels, params_.disparities));
  if (params_.lr_check) checked_ = backend_.create_buffer(disparity_bytes(pixels));
}

SgmMatcher::~SgmMatcher() = default;

size_t SgmMatcher::device_bytes() const {
  size_t bytes = cost_->size() + sum_->size() + (checked_ ? checked_->size() : 0);
  for (int v = 0; v < 2; ++v) bytes += image_[v]->size() + census_[v]->size() + disparity_[v]->size();
  return bytes;
}

DisparityMap SgmMatcher::match(const GrayImage& left, const GrayImage& right) {
  const auto size = [](const ImageShape& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); };
  require(left.shape == shape_ && right.shape == shape_,
          "sgm: views of " + size(left.shape) + " and " + size(right.shape) + " given to a matcher of " + size(shape_));
  require(left.pixels.size() >= shape_.pixels() && right.pixels.size() >= shape_.pixels(),
          "sgm: view pixel data shorter than its shape");
  const GrayImage* views[2] = {&left, &right};
  for (int v = 0; v < 2; ++v) backend_.upload(*image_[v], views[v]->pixels.data(), shape_.pixels());
  const int D = params_.disparities;
  Frame recording = backend_.begin_frame();
  for (int v = 0; v < 2; ++v) backend_.census_transform(*image_[v], *census_[v], shape_);
  backend_.sgm_cost(*census_[0], *census_[1], *cost_, {shape_, D});
  backend_.sgm_aggregate(*cost_, *sum_, {shape_, D, params_.p1, params_.p2, params_.paths});
  // The right view's map only serves the left-right check.
  backend_.sgm_select(*sum_, *disparity_[0], params_.lr_check ? disparity_[1].get() : nullptr,
                      {shape_, D, params_.uniqueness});
  if (params_.lr_check)
    backend_.disparity_lr_check(*disparity_[0], *disparity_[1], *checked_, shape_, params_.lr_max_diff16);
  times_ = recording.submit();
  DisparityMap map{shape_, std::vector<uint16_t>(shape_.pixels())};
  backend_.download(params_.lr_check ? *checked_ : *disparity_[0], map.values.data(), shape_.pixels() * 2);
  return map;
}

DisparityMap compute_sgm(Backend& backend, const GrayImage& left, const GrayImage& right, const SgmParams& params) {
  require(left.shape == right.shape, "sgm: the left and right views differ in size");
  return SgmMatcher(backend, left.shape, params).match(left, right);
}

}  // namespace vkp
