// A rectified stereo pair: both views share the left camera's intrinsics and the right one sits
// the baseline B along +x, so a point at depth z appears d = f·B/z pixels further left in the
// right image. The images are the shaded, textured scene (shading.h) with independent sensor
// noise per view; the true disparity of the left view is written as DESIGN.md's disparity PNG.
#pragma once
#include <opencv2/core.hpp>

#include "sim/renderer.h"

namespace vkp::sim {

struct StereoParams {
  double baseline_m = 0.12;  // Bumblebee2-like
};

// The right camera's view: the left one moved B along its own +x axis.
View right_view(const View& left, double baseline_m);

// 16-bit, value = round(16·d) with d = f·B/z of the left view's true depth, 0 = nothing hit.
cv::Mat true_disparity16(const GBuffer& left, double f, double baseline_m);

}  // namespace vkp::sim
