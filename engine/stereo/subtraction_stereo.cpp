#include "engine/stereo/subtraction_stereo.h"

namespace vkp {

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
