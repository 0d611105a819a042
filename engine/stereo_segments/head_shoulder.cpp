#include "engine/stereo_segments/head_shoulder.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace vkp::seg {

namespace {

// Sizes of one segment in image pixels.
struct Scale {
  double wb = 0;        // w_b(d_k), columns
  double per_m = 0;     // k2 d_k: columns per metre at the segment's depth
  double aspect = 1;    // fy / fx: rows per column
  double area(double m2) const { return m2 * per_m * per_m * aspect; }
};

// The 1D profile of l box blurs of width 3 applied to a unit impulse: c[j] for j = 0..l.
std::vector<double> blur_profile(int l) {
  std::vector<double> c(static_cast<size_t>(2 * l + 1), 0.0);
  c[l] = 1;
  for (int k = 0; k < l; ++k) {
    std::vector<double> n(c.size(), 0.0);
    for (size_t j = 0; j < c.size(); ++j)
      for (int o = -1; o <= 1; ++o) {
        const int i = static_cast<int>(j) + o;
        if (i >= 0 && i < static_cast<int>(c.size())) n[j] += c[i] / 3;
      }
    c = n;
  }
  return {c.begin() + l, c.end()};
}

cv::Mat box_blur(cv::Mat m, int times) {
  for (int k = 0; k < times; ++k) cv::blur(m, m, cv::Size(3, 3), cv::Point(-1, -1), cv::BORDER_CONSTANT);
  return m;
}

// E (eq. 39) on `roi`: the band B = dilate^ks(O) - O (eq. 36) and the edges M, each blurred l_k
// times (eqs. 37-38) and divided by what a straight contour gives on its boundary pixel (the band
// lying on one side of it, the edge on it), so that a perfect straight contour reads 1 and T_m
// = 0.5 means half of that; the seed leaves the scale unsaid.
cv::Mat evidence(const cv::Mat& mask, const cv::Mat& edges, const cv::Rect& roi, int ks, int lk) {
  cv::Mat o = (mask(roi) > 0) / 255;
  cv::Mat dilated;
  cv::dilate(o, dilated, cv::Mat::ones(3, 3, CV_8U), cv::Point(-1, -1), ks, cv::BORDER_CONSTANT, 0);
  cv::Mat band, m;
  cv::Mat(dilated - o).convertTo(band, CV_32F);
  edges(roi).convertTo(m, CV_32F);
  const std::vector<double> c = blur_profile(lk);
  double band0 = 0;
  for (int j = 1; j <= ks && j < static_cast<int>(c.size()); ++j) band0 += c[j];
  cv::Mat bn = box_blur(band, lk) / std::max(band0, 1e-6), mn = box_blur(m, lk) / c[0];
  cv::Mat e;
  cv::min(bn, mn, e);
  cv::min(e, 1.0, e);
  return e;
}

double at(const cv::Mat& e, const cv::Rect& roi, double y, double z) {
  const int c = static_cast<int>(std::lround(y)) - roi.x, r = static_cast<int>(std::lround(z)) - roi.y;
  return c >= 0 && r >= 0 && c < e.cols && r < e.rows ? e.at<float>(r, c) : 0.0;
}

// The mean of E along the polyline through the points, sampled at about one pixel (eq. 43's
// 1/n sum over the template's n points).
double mean_along(const cv::Mat& e, const cv::Rect& roi, const std::array<cv::Point2d, 12>& p) {
  double sum = at(e, roi, p.back().x, p.back().y);
  int n = 1;
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    const cv::Point2d d = p[i + 1] - p[i];
    const int steps = std::max(1, static_cast<int>(std::ceil(std::hypot(d.x, d.y))));
    for (int j = 0; j < steps; ++j, ++n) sum += at(e, roi, p[i].x + d.x * j / steps, p[i].y + d.y * j / steps);
  }
  return sum / n;
}

// Eq. 42: a shoulder point moved along its row to the largest evidence within [lo, hi].
double strongest_column(const cv::Mat& e, const cv::Rect& roi, double lo, double hi, double z, double start) {
  double best = start, value = -1;
  for (int y = static_cast<int>(std::ceil(lo)); y <= static_cast<int>(std::floor(hi)); ++y) {
    const double v = at(e, roi, y, z);
    if (v > value) value = v, best = y;
  }
  return best;
}

struct Placement {
  double y_star = 0, head_shift = 0, z = 0, gamma = 1;
};

// Eqs. 40-42: the template scaled to gamma w_b, placed with its crown at (y*, z), the head and
// neck (c3-c10) shifted onto the head's centre, the shoulders moved to the strongest evidence.
std::array<cv::Point2d, 12> deform(const cv::Mat& e, const cv::Rect& roi, const Scale& s, const Placement& at_) {
  const auto& t = head_shoulder_template();
  std::array<cv::Point2d, 12> p;
  const double w = at_.gamma * s.wb;
  for (size_t i = 0; i < t.size(); ++i) {
    const bool head = i >= 2 && i <= 9;
    p[i] = {at_.y_star + t[i].x * w + (head ? at_.head_shift : 0), at_.z + t[i].y * w * s.aspect};
  }
  const double reach = 0.2 * s.wb;
  for (int i : {0, 1}) p[i].x = strongest_column(e, roi, p[i].x - reach, std::min(p[i].x + reach, p[2].x - 1), p[i].y, p[i].x);
  for (int i : {10, 11}) p[i].x = strongest_column(e, roi, std::max(p[i].x - reach, p[9].x + 1), p[i].x + reach, p[i].y, p[i].x);
  return p;
}

struct HeadFit {
  int z_top = -1, hh = 0;
  double column = 0;
  std::string failed;
};

// Eqs. 31-35 on the region's rows and columns.
HeadFit fit_head(const cv::Mat& mask, const Scale& s, double row_limit, const VerificationOptions& o) {
  HeadFit h;
  const cv::Rect box = cv::boundingRect(mask);
  const double total = box.area() > 0 ? cv::countNonZero(mask(box)) : 0;
  if (total < o.min_area_fraction * s.area(o.silhouette_area_m2)) return h.failed = "size", h;  // eq. 32
  h.z_top = box.y;
  // Eq. 5 again: a person's top lies below the height limit HL. A wall or a tall cupboard, cut
  // out of D over all rows (eq. 29), reaches above it (or out of the image) and has no head.
  if (h.z_top < row_limit) return h.failed = "height limit", h;
  h.hh = std::max(1, static_cast<int>(std::lround(o.head_height_m * s.per_m * s.aspect)));
  const double head_m2 = o.head_fill * 0.4 * (s.wb / s.per_m) * o.head_height_m;
  const double th = o.k3 * s.area(head_m2);
  auto rows = [&](int z0, int z1) {
    z0 = std::clamp(z0, 0, mask.rows), z1 = std::clamp(z1, 0, mask.rows);
    return z1 > z0 ? cv::countNonZero(mask.rowRange(z0, z1)) : 0;
  };
  if (rows(h.z_top, h.z_top + h.hh) <= th || rows(h.z_top + h.hh, h.z_top + 2 * h.hh) <= th)  // eq. 31
    return h.failed = "head sums", h;
  const cv::Mat head = mask.rowRange(h.z_top, std::min(mask.rows, h.z_top + h.hh + 1)) > 0;  // eq. 33
  double sum = 0, weighted = 0;
  for (int z = 0; z < head.rows; ++z)
    for (int y = 0; y < head.cols; ++y)
      if (head.at<uint8_t>(z, y)) sum += 1, weighted += y;
  h.column = weighted / std::max(sum, 1.0);  // eq. 34
  const double hw = 0.4 * s.wb;               // eq. 35
  const int l = std::max(0, static_cast<int>(std::lround(h.column - hw / 2)));
  const int r = std::min(mask.cols - 1, static_cast<int>(std::lround(h.column + hw / 2)));
  const int portion = r >= l ? cv::countNonZero(head.colRange(l, r + 1)) : 0;
  if (portion < hw * h.hh / 2) h.failed = "head width";
  return h;
}

cv::Rect template_roi(const cv::Mat& mask, const Scale& s, const HeadFit& h, double y_star, int pad) {
  const double reach = 0.5 * 1.2 * s.wb + 0.2 * s.wb + std::abs(h.column - y_star);
  const int x0 = static_cast<int>(std::floor(std::min(y_star, h.column) - reach)) - pad;
  const int x1 = static_cast<int>(std::ceil(std::max(y_star, h.column) + reach)) + pad;
  const int y0 = h.z_top - static_cast<int>(std::ceil(0.2 * s.wb)) - pad;
  const int y1 = h.z_top + static_cast<int>(std::ceil((0.4 + 1.2 * 1.1 * s.aspect) * s.wb)) + pad;
  return cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1) & cv::Rect(0, 0, mask.cols, mask.rows);
}

}  // namespace

const std::array<cv::Point2d, 12>& head_shoulder_template() {
  static const std::array<cv::Point2d, 12> t = {{{-0.50, 1.10}, {-0.46, 0.74}, {-0.15, 0.60}, {-0.12, 0.50},
                                                 {-0.20, 0.30}, {-0.13, 0.05}, {0.13, 0.05}, {0.20, 0.30},
                                                 {0.12, 0.50}, {0.15, 0.60}, {0.46, 0.74}, {0.50, 1.10}}};
  return t;
}

cv::Mat canny_edges(const cv::Mat& left_gray, const VerificationOptions& o) {
  cv::Mat edges;
  cv::Canny(left_gray, edges, o.canny_low, o.canny_high);
  return edges / 255;
}

Verification verify_head_shoulder(const cv::Mat& mask, const cv::Mat& edges, double d_k, double y_star,
                                  const YdParams& params, const VerificationOptions& o) {
  Verification v;
  const Scale s{params.body_width_px(d_k), d_k / params.baseline_m, params.fy / params.fx};
  const HeadFit h = fit_head(mask, s, params.row_limit(d_k), o);
  v.z_top = h.z_top;
  v.head_column = h.column;
  if (!h.failed.empty()) return v.rejected_by = h.failed, v;
  const int ks = std::max(1, o.match_window / 2);
  const int lk = std::max(1, static_cast<int>(std::lround(o.blur_fraction * s.wb)));
  const cv::Rect roi = template_roi(mask, s, h, y_star, ks + lk + 2);
  const cv::Mat e = evidence(mask, edges, roi, ks, lk);
  const int z_lo = h.z_top - static_cast<int>(std::lround(0.2 * s.wb));
  const int z_hi = h.z_top + static_cast<int>(std::lround(0.4 * s.wb));
  for (double gamma : o.gammas)
    for (int z = z_lo; z <= z_hi; ++z) {
      const auto p = deform(e, roi, s, {y_star, h.column - y_star, static_cast<double>(z), gamma});
      const double n = mean_along(e, roi, p);
      if (n > v.score) {
        v.score = n;
        v.gamma = gamma;
        v.polygon.assign(p.begin(), p.end());
      }
    }
  v.accepted = v.score > o.threshold;
  if (!v.accepted) v.rejected_by = "template";
  return v;
}

}  // namespace vkp::seg
