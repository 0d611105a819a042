// 8-bit images as OpenCV matrices and back, for the parts built on OpenCV (file reading and
// writing of stereo views and disparity maps is in include/vkpeople/io.hpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <vkpeople/frames.hpp>
#include <vkpeople/io.hpp>

#include "engine/kernels/image_layout.h"

namespace vkp {

// The same pixels as a cv::Mat header (no copy; OpenCV callers must only read it) and back
// (a copy; Error unless the Mat is 8-bit single-channel), for the OpenCV-based parts.
cv::Mat as_mat(const GrayImage& image);
GrayImage to_gray_image(const cv::Mat& image);

}  // namespace vkp
