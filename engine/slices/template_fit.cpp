#include "engine/slices/template_fit.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"

namespace vkp::slices {

cv::Mat contour_distance(const std::vector<cv::Point>& contour, cv::Size size) {
  cv::Mat image(size, CV_8U, cv::Scalar(255));
  const std::vector<std::vector<cv::Point>> curves{contour};
  cv::polylines(image, curves, true, cv::Scalar(0), 1, cv::LINE_8);
  cv::Mat distance;
  cv::distanceTransform(image, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return distance;
}

namespace {

// D at (x, y), bilinear; false outside the map's pixel centres.
bool sample(const cv::Mat& d, double x, double y, double& out) {
  if (!(x >= 0 && y >= 0 && x <= d.cols - 1 && y <= d.rows - 1)) return false;
  const int x0 = std::min(static_cast<int>(x), d.cols - 2 < 0 ? 0 : d.cols - 2);
  const int y0 = std::min(static_cast<int>(y), d.rows - 2 < 0 ? 0 : d.rows - 2);
  const int x1 = std::min(x0 + 1, d.cols - 1), y1 = std::min(y0 + 1, d.rows - 1);
  const double fx = x - x0, fy = y - y0;
  const double top = d.at<float>(y0, x0) * (1 - fx) + d.at<float>(y0, x1) * fx;
  const double bottom = d.at<float>(y1, x0) * (1 - fx) + d.at<float>(y1, x1) * fx;
  out = top * (1 - fy) + bottom * fy;
  return true;
}

}  // namespace

double match_error(const cv::Mat& distance, const std::vector<cv::Point2d>& points, cv::Point2d at, double c,
                   cv::Point2d* gradient) {
  require(distance.type() == CV_32F && !distance.empty(), "match_error: the distance map must be a CV_32F image");
  require(!points.empty() && c > 0, "match_error: needs template points and c > 0");
  const double c2 = c * c;
  double sum = 0;
  cv::Point2d g(0, 0);
  for (const cv::Point2d& p : points) {
    const double x = at.x + p.x, y = at.y + p.y;
    double d;
    if (!sample(distance, x, y, d)) {
      sum += 1;
      continue;
    }
    const double q = c2 + d * d;
    sum += 1 - c2 / q;
    if (gradient == nullptr) continue;
    // de/dD = 2 c^2 D / (c^2 + D^2)^2, times D's gradient by central differences.
    double xl, xr, yu, yd;
    if (!sample(distance, x - 1, y, xl)) xl = d;
    if (!sample(distance, x + 1, y, xr)) xr = d;
    if (!sample(distance, x, y - 1, yu)) yu = d;
    if (!sample(distance, x, y + 1, yd)) yd = d;
    const double k = 2 * c2 * d / (q * q);
    g += cv::Point2d(k * (xr - xl) / 2, k * (yd - yu) / 2);
  }
  const double n = static_cast<double>(points.size());
  if (gradient != nullptr) *gradient = g / n;
  return sum / n;
}

namespace {

// One coordinate of iRprop-: returns the move and updates its step and last gradient.
double rprop_move(double g, double& last, double& step, const RpropParams& p) {
  if (g * last > 0) {
    step = std::min(step * p.grow, p.max_step);
  } else if (g * last < 0) {
    step = std::max(step * p.shrink, p.min_step);
    last = 0;
    return 0;
  }
  last = g;
  return g > 0 ? -step : g < 0 ? step : 0;
}

}  // namespace

FitResult rprop_fit(const cv::Mat& distance, const std::vector<cv::Point2d>& points, cv::Point2d start, double c,
                    const RpropParams& params) {
  FitResult r;
  r.start = start;
  cv::Point2d at = start, g, last(0, 0);
  double step_x = params.initial_step, step_y = params.initial_step;
  for (int i = 0; i < params.iterations; ++i) {
    match_error(distance, points, at, c, &g);
    at.x += rprop_move(g.x, last.x, step_x, params);
    at.y += rprop_move(g.y, last.y, step_y, params);
  }
  r.position = at;
  r.error = match_error(distance, points, at, c);
  return r;
}

namespace {

// Region pixels per section, and the start in section s.
std::vector<int> section_counts(const cv::Mat& mask, int n) {
  std::vector<int> counts(static_cast<size_t>(n));
  for (int s = 0; s < n; ++s) counts[static_cast<size_t>(s)] = cv::countNonZero(mask.colRange(s * mask.cols / n, (s + 1) * mask.cols / n));
  return counts;
}

cv::Point2d section_start(const cv::Mat& mask, int s, int n, double head_radius_px) {
  const int x0 = s * mask.cols / n, x1 = (s + 1) * mask.cols / n;
  int top = 0;
  for (int y = 0; y < mask.rows; ++y)
    if (cv::countNonZero(mask.row(y).colRange(x0, x1)) > 0) {
      top = y;
      break;
    }
  return {(x0 + x1 - 1) / 2.0, top + head_radius_px};
}

int section_count(const cv::Mat& mask, int sections) {
  require(mask.type() == CV_8U && !mask.empty() && sections >= 1, "start_position: needs a CV_8U mask and sections >= 1");
  return std::min(sections, mask.cols);
}

}  // namespace

cv::Point2d start_position(const cv::Mat& mask, int sections, double head_radius_px) {
  const int n = section_count(mask, sections);
  const std::vector<int> counts = section_counts(mask, n);
  const int best = static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  return section_start(mask, best, n, head_radius_px);
}

std::vector<cv::Point2d> start_positions(const cv::Mat& mask, int sections, double head_radius_px) {
  const int n = section_count(mask, sections);
  const std::vector<int> counts = section_counts(mask, n);
  std::vector<int> peaks;
  for (int s = 0; s < n; ++s) {
    const int here = counts[static_cast<size_t>(s)];
    const bool above_left = s == 0 || here > counts[static_cast<size_t>(s - 1)];
    int right = s + 1;
    while (right < n && counts[static_cast<size_t>(right)] == here) ++right;  // a plateau: compare past it
    const bool above_right = right == n || here > counts[static_cast<size_t>(right)];
    if (above_left && above_right && here > 0) peaks.push_back(s);
  }
  std::stable_sort(peaks.begin(), peaks.end(),
                   [&](int a, int b) { return counts[static_cast<size_t>(a)] > counts[static_cast<size_t>(b)]; });
  std::vector<cv::Point2d> out;
  for (int s : peaks) out.push_back(section_start(mask, s, n, head_radius_px));
  return out;
}

}  // namespace vkp::slices
