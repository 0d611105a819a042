#include "engine/slices/head_shoulder_template.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vkp::slices {

namespace {

constexpr double kStepM = 0.015;

// Points every kStepM along the segment a -> b (a included, b not).
void add_segment(std::vector<cv::Point2d>& out, cv::Point2d a, cv::Point2d b) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(1, static_cast<int>(std::round(length / kStepM)));
  for (int i = 0; i < n; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / n));
}

std::vector<cv::Point2d> make_outline() {
  std::vector<cv::Point2d> out;
  // The head from the left of the neck over the top to its right: the circle down to 50 degrees
  // below the horizontal on each side (the chin and jaw are hidden in a front view's outline).
  const double r = kHeadRadiusM;
  const double from = std::numbers::pi * (180.0 + 50.0) / 180.0;  // lower left, y down: angle to -y
  const int n = static_cast<int>(std::round(r * (2 * std::numbers::pi * 260.0 / 360.0) / kStepM));
  cv::Point2d left_neck, right_neck;
  for (int i = 0; i <= n; ++i) {
    // Sweep clockwise on screen from lower left (230 deg) through the top (90 deg, y = -r) to
    // lower right (-50 deg).
    const double a = from - (static_cast<double>(i) / n) * std::numbers::pi * 280.0 / 180.0;
    const cv::Point2d p(r * std::cos(a), -r * std::sin(a));
    if (i == 0) left_neck = p;
    if (i == n) right_neck = p;
    out.push_back(p);
  }
  // Neck down to the shoulders, the shoulders' slope, and the upper arms.
  const cv::Point2d l_neck(-0.06, 0.14), r_neck(0.06, 0.14);
  const cv::Point2d l_shoulder(-0.19, 0.22), r_shoulder(0.19, 0.22);
  const cv::Point2d l_arm(-0.23, 0.40), r_arm(0.23, 0.40);
  add_segment(out, left_neck, l_neck);
  add_segment(out, l_neck, l_shoulder);
  add_segment(out, l_shoulder, l_arm);
  add_segment(out, right_neck, r_neck);
  add_segment(out, r_neck, r_shoulder);
  add_segment(out, r_shoulder, r_arm);
  return out;
}

}  // namespace

const std::vector<cv::Point2d>& head_shoulder_outline() {
  static const std::vector<cv::Point2d> outline = make_outline();
  return outline;
}

double template_pixels_per_metre(double depth_m, double focal_px, const FitParams& fit) {
  const double d = std::clamp(depth_m, 1.0, 9.0);
  const double s = fit.scale_a * std::log(d) + fit.scale_b;
  return std::max(s, 1.0) * focal_px / fit.scale_metre;
}

std::vector<cv::Point2d> scaled_outline(double pixels_per_metre) {
  std::vector<cv::Point2d> out;
  for (const cv::Point2d& p : head_shoulder_outline()) out.push_back(p * pixels_per_metre);
  return out;
}

}  // namespace vkp::slices
