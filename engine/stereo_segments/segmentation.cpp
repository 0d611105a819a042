#include "engine/stereo_segments/segmentation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vkp::seg {

namespace {

double column_taps_sum(const YdParams& params, double d) {
  const double wb = params.body_width_px(d);
  const int half = static_cast<int>(std::floor(wb / 4));
  const double sigma = wb / (8 * std::sqrt(-std::log(0.5)));
  double sum = 1;
  for (int u = 1; u <= half; ++u) sum += 2 * std::exp(-(u / sigma) * (u / sigma));
  return sum;
}

double row_sum(const YdPlane& p, int b, int y0, int y1) {
  double s = 0;
  for (int y = y0; y <= y1; ++y) s += p.at(b, y);
  return s;
}

// The bin holding disparity d (bins are centred on b / bins_per_pixel).
int bin_of(const YdPlaneShape& s, double d) { return static_cast<int>(std::lround(d * s.bins_per_pixel)); }

// The margin near `start` refined to a valley of H_y (eq. 25): the smallest H_y within bn of it,
// on the segment's side of the peak; among equal values (the zeros past a peak's edge) the one
// nearest the peak, so the segment ends where its evidence does.
int refine_margin(const std::vector<double>& hy, int start, int bn, int peak, int step) {
  const int n = static_cast<int>(hy.size());
  int best = std::clamp(start, 0, n - 1);
  for (int o = -bn; o <= bn; ++o) {
    const int y = start + o;
    if (y < 0 || y >= n || (y - peak) * step < 0) continue;
    const bool nearer = std::abs(y - peak) < std::abs(best - peak);
    if (hy[y] < hy[best] || (hy[y] == hy[best] && nearer)) best = y;
  }
  return best;
}

// Eq. 23's arg max; on a flat top (a body wider than the filter's reach) the middle of the run of
// equal maxima, so that +-0.4 w_b is centred on the body and not on its left end.
int peak_of(const std::vector<double>& hy) {
  const int first = static_cast<int>(std::max_element(hy.begin(), hy.end()) - hy.begin());
  int last = first;
  while (last + 1 < static_cast<int>(hy.size()) && hy[last + 1] == hy[first]) ++last;
  return (first + last) / 2;
}

struct Edge {
  int bin = -1;
  double ratio = 0;
};

// Eq. 17: the first bin from d_max down to d_min whose H_d exceeds T_d.
Edge nearest_edge(const std::vector<double>& hd, const std::vector<double>& td, int b_min) {
  for (int b = static_cast<int>(hd.size()) - 1; b >= b_min; --b)
    if (hd[b] > td[b]) return {b, hd[b] / td[b]};
  return {};
}

// Eqs. 26-27: the range grows bin by bin towards `limit` while H*_d stays above `floor_mass`.
int widen(const YdPlane& p, int from, int limit, int step, int y0, int y1, double floor_mass) {
  int b = from;
  while ((limit - b) * step > 0 && row_sum(p, b + step, y0, y1) > floor_mass) b += step;
  return b;
}

YdSegment cut_one(YdPlane& p, const YdParams& params, const Edge& edge, int b_min, const SegmentationOptions& o) {
  const YdPlaneShape& s = p.shape;
  const double k1 = params.k1(), dh = params.thickness_m;
  YdSegment seg;
  seg.edge_bin = edge.bin;
  seg.edge_ratio = edge.ratio;
  const double d_plus = s.disparity_of_bin(edge.bin);
  seg.d_k = 2 * k1 * d_plus / (2 * k1 + dh * d_plus);                 // eq. 20
  const double d_minus = k1 * d_plus / (k1 + dh * d_plus);            // eq. 21
  const int lo = std::clamp(bin_of(s, d_minus), b_min, edge.bin), hi = edge.bin;
  std::vector<double> hy(static_cast<size_t>(s.columns), 0.0);       // eq. 22
  for (int b = lo; b <= hi; ++b)
    for (int y = 0; y < s.columns; ++y) hy[y] += p.at(b, y);
  seg.column = peak_of(hy);  // eq. 23
  const double wb = params.body_width_px(seg.d_k);
  const int half = static_cast<int>(std::lround(0.4 * wb)), bn = static_cast<int>(std::lround(0.2 * wb));
  seg.col_lo = refine_margin(hy, std::max(0, seg.column - half), bn, seg.column, -1);            // eqs. 24-25
  seg.col_hi = refine_margin(hy, std::min(s.columns - 1, seg.column + half), bn, seg.column, 1);
  const double dh2 = dh / 2;                                                                      // eq. 26
  const double up = k1 - dh2 * d_plus > 0 ? k1 * d_plus / (k1 - dh2 * d_plus) : std::numeric_limits<double>::infinity();
  const double down = k1 * d_minus / (k1 + dh2 * d_minus);
  // Clamped as a double: an unbounded d-hat+ (eq. 26 past the camera) must not reach the int cast.
  const int up_bin = static_cast<int>(std::min<double>(s.bins - 1, std::floor(up * s.bins_per_pixel)));
  const int down_bin = std::max(b_min, static_cast<int>(std::ceil(down * s.bins_per_pixel)));
  const double floor_mass = o.widen_factor * wb / 8;
  seg.bin_hi = widen(p, hi, up_bin, 1, seg.col_lo, seg.col_hi, floor_mass);                        // eq. 27
  seg.bin_lo = widen(p, lo, down_bin, -1, seg.col_lo, seg.col_hi, floor_mass);
  int best = seg.bin_lo;                                                                          // eq. 28
  for (int b = seg.bin_lo; b <= seg.bin_hi; ++b)
    if (row_sum(p, b, seg.col_lo, seg.col_hi) > row_sum(p, best, seg.col_lo, seg.col_hi)) best = b;
  seg.d_star = s.disparity_of_bin(best);
  for (int b = seg.bin_lo; b <= seg.bin_hi; ++b)                                                  // eq. 30
    for (int y = seg.col_lo; y <= seg.col_hi; ++y) p.psi_hat[static_cast<size_t>(b) * s.columns + y] = 0;
  return seg;
}

}  // namespace

double silhouette_area_m2(const YdParams& params, const SegmentationOptions& o) {
  return o.silhouette_fill * o.person_height_m * params.width_m;
}

double person_threshold(const YdParams& params, const YdPlaneShape& shape, int bin, const SegmentationOptions& o) {
  const double d = shape.disparity_of_bin(bin);
  const double per_px = d / params.baseline_m;  // k2 d: pixels per metre across at disparity d
  return o.k_d * silhouette_area_m2(params, o) * per_px * per_px * (params.fy / params.fx) * column_taps_sum(params, d);
}

std::vector<YdSegment> segment_yd_plane(YdPlane& plane, const YdParams& params, const SegmentationOptions& o) {
  const YdPlaneShape& s = plane.shape;
  const int b_min = std::max(1, static_cast<int>(std::ceil(params.k1() / o.max_range_m * s.bins_per_pixel)));
  std::vector<double> hd(static_cast<size_t>(s.bins), 0.0), td(static_cast<size_t>(s.bins), 0.0);
  for (int b = 0; b < s.bins; ++b) {
    hd[b] = row_sum(plane, b, 0, s.columns - 1);
    td[b] = person_threshold(params, s, std::max(b, 1), o);
  }
  std::vector<YdSegment> out;
  while (static_cast<int>(out.size()) < o.max_segments) {
    const Edge edge = nearest_edge(hd, td, b_min);
    if (edge.bin < 0) break;
    out.push_back(cut_one(plane, params, edge, b_min, o));
    for (int b = out.back().bin_lo; b <= out.back().bin_hi; ++b) hd[b] = row_sum(plane, b, 0, s.columns - 1);
  }
  return out;
}

SegmentBox segment_box(const YdSegment& seg, const YdPlaneShape& shape) {
  const int step = 1 << shape.shift(), half = step >> 1;
  SegmentBox box;
  box.col_lo = seg.col_lo;
  box.col_hi = seg.col_hi;
  box.value_lo = std::max(1, seg.bin_lo * step - half);
  box.value_hi = std::min(65535, seg.bin_hi * step + half - 1);
  return box;
}

}  // namespace vkp::seg
