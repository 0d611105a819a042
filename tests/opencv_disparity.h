// OpenCV's StereoBM/StereoSGBM output (CV_16S, 16 d, negative = no match) as a vkpeople
// DisparityMap, so the accuracy tests score OpenCV with the same metric code as ours. d = 0 is
// a match and is kept as 1 (1/16 px), the way our maps keep it, since 0 means "no match".
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/stereo/stereo_image.h"

namespace vkp::test {

inline DisparityMap from_opencv_disparity(const cv::Mat& disp) {
  DisparityMap m{{disp.cols, disp.rows}, std::vector<uint16_t>(static_cast<size_t>(disp.cols) * disp.rows)};
  for (int y = 0; y < disp.rows; ++y)
    for (int x = 0; x < disp.cols; ++x) {
      const int v = disp.at<int16_t>(y, x);
      m.values[static_cast<size_t>(y) * disp.cols + x] = static_cast<uint16_t>(v < 0 ? 0 : std::max(v, 1));
    }
  return m;
}

}  // namespace vkp::test
