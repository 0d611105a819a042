#include "engine/planview/silhouette.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace vkp::planview {

namespace {

// The largest 8-connected part of a mask, alone.
cv::Mat largest_part(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0, best_area = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area > best_area) best = i, best_area = area;
  }
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8U);
  if (best > 0) out.setTo(255, labels == best);
  return out;
}

int first_row_set(const cv::Mat& mask) {
  for (int r = 0; r < mask.rows; ++r)
    if (cv::countNonZero(mask.row(r)) > 0) return r;
  return mask.rows;
}

}  // namespace

Silhouette extract_silhouette(const std::vector<Eigen::Vector2d>& points, double spacing_m,
                              const SilhouetteParams& params) {
  Silhouette out;
  if (points.size() < 3) return out;
  const double pitch = std::max(params.min_pixel_m, std::isfinite(spacing_m) ? spacing_m : 0.0);
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const int margin = 3;  // room for the closing and for a contour that does not touch the border
  const int cols = static_cast<int>(std::ceil((hi.x() - lo.x()) / pitch)) + 1 + 2 * margin;
  const int rows = static_cast<int>(std::ceil((hi.y() - lo.y()) / pitch)) + 1 + 2 * margin;
  if (cols > 4096 || rows > 4096) return out;  // not a person-sized blob
  cv::Mat raster = cv::Mat::zeros(rows, cols, CV_8U);
  for (const auto& p : points) {
    const int c = margin + static_cast<int>(std::lround((p.x() - lo.x()) / pitch));
    const int r = margin + static_cast<int>(std::lround((hi.y() - p.y()) / pitch));
    raster.at<uint8_t>(r, c) = 255;
  }
  // Close the gaps between readings (one to two pixels apart at this pitch).
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5});
  cv::morphologyEx(raster, raster, cv::MORPH_CLOSE, disc);
  raster = largest_part(raster);
  const int top = first_row_set(raster);
  if (top >= rows) return out;
  // Eq. 3: keep the rows within C_y of the top.
  const int keep = static_cast<int>(std::lround(params.shape_height_m / pitch));
  if (top + keep + 1 < rows) raster.rowRange(top + keep + 1, rows).setTo(0);
  raster = largest_part(raster);
  if (cv::countNonZero(raster) < params.min_pixels) return out;

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(raster, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return out;
  const auto& c = *std::max_element(contours.begin(), contours.end(),
                                    [](const auto& a, const auto& b) { return a.size() < b.size(); });
  if (c.size() < 4) return out;
  out.contour.reserve(c.size());
  for (const cv::Point& q : c)
    out.contour.emplace_back(lo.x() + (q.x - margin) * pitch, hi.y() - (q.y - margin) * pitch);
  out.mask = raster;
  out.pixel_m = pitch;
  out.top_m = hi.y() - (top - margin) * pitch;
  return out;
}

}  // namespace vkp::planview
