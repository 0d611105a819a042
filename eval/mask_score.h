// Pixel precision and recall of a foreground mask against the true person pixels.
#pragma once
#include <cstdint>

#include <opencv2/core.hpp>

namespace vkp {

struct MaskScore {
  int64_t true_positive = 0, false_positive = 0, false_negative = 0;
  double precision() const;  // 1 when the mask is empty (nothing claimed, nothing wrong)
  double recall() const;     // 1 when there is no person pixel
  MaskScore& operator+=(const MaskScore& o);
};

// mask: CV_8UC1, foreground where non-zero; truth: any single-channel integer image, person
// where non-zero (the simulator's labels). Throws Error when the sizes differ.
MaskScore score_mask(const cv::Mat& mask, const cv::Mat& truth);

}  // namespace vkp
