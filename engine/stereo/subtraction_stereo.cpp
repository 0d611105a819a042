#include "engine/stereo/subtraction_stereo.h"

#include <cstring>

#include "engine/error.h"

namespace vkp {

cv::Mat as_mat(const GrayImage& image) {
  // OpenCV's header does not write through a const pointer; the callers here only read it.
  return cv::Mat(image.shape.height, image.shape.width, CV_8UC1, const_cast<uint8_t*>(image.pixels.data()));
}

GrayImage to_gray_image(const cv::Mat& mask) {
  require(mask.type() == CV_8UC1, "to_gray_image: expected an 8-bit single-channel image");
  GrayImage g{{mask.cols, mask.rows}, std::vector<uint8_t>(static_cast<size_t>(mask.cols) * mask.rows)};
  for (int y = 0; y < mask.rows; ++y) std::memcpy(&g.pixels[static_cast<size_t>(y) * mask.cols], mask.ptr(y), mask.cols);
  return g;
}

SubtractionStereo::SubtractionStereo(Backend& backend, const BlockMatchParams& params, bool lr_check,
                                     const BackgroundParams& background)
    : background_(backend, params.shape, background), matcher_(backend, params, lr_check) {}

void SubtractionStereo::learn(const GrayImage& left, const GrayImage& right) {
  background_.learn(as_mat(left), as_mat(right));
}

SubtractionResult SubtractionStereo::compute(const GrayImage& left, const GrayImage& right) {
  SubtractionResult r;
  r.masks = background_.apply(as_mat(left), as_mat(right));
  times_ = background_.last_times();
  const GrayImage mask = to_gray_image(r.masks.left.foreground);
  r.disparity = matcher_.compute(left, right, &mask);
  times_.insert(times_.end(), matcher_.last_times().begin(), matcher_.last_times().end());
  return r;
}

}  // namespace vkp
