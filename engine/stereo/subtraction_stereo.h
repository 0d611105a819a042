// Subtraction stereo (seed 000, METHODS.md A.1): background subtraction on both views, then
// block matching only at the left view's foreground pixels, so the matching cost follows the
// area of what moved. One StereoBackground and one BlockMatcher on the same Backend.
//
//   SubtractionStereo s(backend, default_block_match_params({640, 480}, 64));
//   s.learn(empty_left, empty_right);            // the person-free views L0, R0
//   SubtractionResult r = s.compute(left, right);  // r.disparity is 0 off the foreground
#pragma once
#include <opencv2/core.hpp>

#include "engine/background/background_model.h"
#include "engine/stereo/block_matcher.h"
#include "engine/stereo/stereo_image.h"

namespace vkp {

struct SubtractionResult {
  DisparityMap disparity;  // left view; 0 = background or no match
  StereoMasks masks;       // both views' labels and cleaned foreground
};

class SubtractionStereo {
 public:
  SubtractionStereo(Backend& backend, const BlockMatchParams& params, bool lr_check = false,
                    const BackgroundParams& background = {});

  // Learns the person-free views (8-bit grey, params.shape). Throws Error on a size mismatch.
  void learn(const GrayImage& left, const GrayImage& right);
  // Masks both views (updating the model), then matches the left view's foreground.
  SubtractionResult compute(const GrayImage& left, const GrayImage& right);

  // Background and matching kernels of the last compute(), in submission order.
  std::vector<KernelTime> last_times() const { return times_; }

 private:
  StereoBackground background_;
  BlockMatcher matcher_;
  std::vector<KernelTime> times_;
};

}  // namespace vkp
