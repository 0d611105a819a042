// Seed 003's one head-shoulder (omega) template: the outline of a head, neck and shoulders seen
// from the front, as points in metres around the head's centre (x right, y down), and its size in
// pixels at a region's depth by eq. 5.
#pragma once
#include <vector>

#include <opencv2/core.hpp>

#include "engine/slices/slices_model.h"

namespace vkp::slices {

// The head's radius in the template, metres.
constexpr double kHeadRadiusM = 0.1;

// The outline sampled about every 1.5 cm: the head's circle from ear to ear over the top, the
// neck, the shoulders' slopes and the upper arms' outer sides.
const std::vector<cv::Point2d>& head_shoulder_outline();

// Eq. 5, s = scale_a ln d + scale_b with d clamped to [1 m, 9 m], as the template's pixels per
// metre on a camera of focal length focal_px: s * focal_px / scale_metre.
double template_pixels_per_metre(double depth_m, double focal_px, const FitParams& fit);

// The outline in pixels, scaled to pixels_per_metre.
std::vector<cv::Point2d> scaled_outline(double pixels_per_metre);

}  // namespace vkp::slices
