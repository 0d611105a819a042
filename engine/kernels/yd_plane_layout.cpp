#include "engine/kernels/yd_plane_layout.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "engine/core/error.h"
#include "engine/stereo/yd_params.h"

namespace vkp {

namespace {

// 2 sqrt(-ln 0.5): G = 0.5 at half of each half range (eqs. 13, 15).
const double kHalfPoint = 2.0 * std::sqrt(-std::log(0.5));

// exp(-(offset / sigma)^2) (eqs. 12, 15: the seed's Gaussians have no factor 2); the centre tap
// is 1 even where sigma is 0 (no spread at d = 0).
float gaussian(int offset, double sigma) {
  if (offset == 0) return 1.0f;
  if (!(sigma > 0)) return 0.0f;
  const double t = offset / sigma;
  return static_cast<float>(std::exp(-t * t));
}

// floor(x) clamped to [0, cap], x >= 0 or +inf.
int whole_bins(double x, int cap) { return x >= cap ? cap : static_cast<int>(std::floor(x)); }

}  // namespace

int YdPlaneShape::shift() const { return std::countr_zero(static_cast<unsigned>(kDisparityScale / bins_per_pixel)); }

void YdPlaneShape::validate() const {
  require(columns > 0 && columns <= kMaxImageSide, "Y-D plane: columns (image columns) must be 1.." +
                                                       std::to_string(kMaxImageSide) + ", got " +
                                                       std::to_string(columns));
  require(bins > 0 && bins <= 65536, "Y-D plane: bins must be 1..65536, got " + std::to_string(bins));
  require(bins_per_pixel == 1 || bins_per_pixel == 2 || bins_per_pixel == 4 || bins_per_pixel == 8 ||
              bins_per_pixel == 16,
          "Y-D plane: bins per pixel must be 1, 2, 4, 8 or 16, got " + std::to_string(bins_per_pixel));
}

YdPlaneShape yd_plane_shape(int width, double max_disparity, int bins_per_pixel) {
  require(max_disparity > 0 && max_disparity < 4096, "Y-D plane: max disparity must be in (0, 4096) px");
  YdPlaneShape s{width, static_cast<int>(std::ceil(max_disparity * bins_per_pixel)) + 1, bins_per_pixel};
  s.validate();
  return s;
}

std::vector<int32_t> yd_row_limits(const YdParams& params, const YdPlaneShape& shape) {
  params.validate();
  shape.validate();
  std::vector<int32_t> limits(shape.bins, params.image_height);
  for (int b = 1; b < shape.bins; ++b) {
    const double z = std::ceil(params.row_limit(shape.disparity_of_bin(b)));
    limits[b] = static_cast<int32_t>(std::clamp(z, 0.0, static_cast<double>(params.image_height)));
  }
  return limits;
}

ScaleAdaptiveTaps scale_adaptive_taps(const YdParams& params, const YdPlaneShape& shape) {
  params.validate();
  shape.validate();
  ScaleAdaptiveTaps t;
  t.bins = shape.bins;
  t.words.resize(static_cast<size_t>(shape.bins) * ScaleAdaptiveTaps::kHeaderWords);
  const double bpp = shape.bins_per_pixel;
  for (int b = 0; b < shape.bins; ++b) {
    const double d = shape.disparity_of_bin(b);
    const DisparityRange r = params.thickness_range(d);
    // eq. 13 in bins: sigma_d+- = (d+ - d) / (2 sqrt(-ln 0.5)), (d - d-) / (...); taps over [d-, d+] (eq. 14).
    const double up = (r.hi - d) * bpp, down = (d - r.lo) * bpp;
    const int d_hi = whole_bins(up, shape.bins - 1 - b), d_lo = -whole_bins(down, b);
    // eqs. 15-16: sigma_y = w_b / (8 sqrt(-ln 0.5)) over +-w_b / 4.
    const double wb = params.body_width_px(d);
    const int y_half = whole_bins(wb / 4, shape.columns - 1);
    const auto start = static_cast<uint32_t>(t.words.size());
    uint32_t* head = &t.words[static_cast<size_t>(b) * ScaleAdaptiveTaps::kHeaderWords];
    head[0] = static_cast<uint32_t>(d_lo);
    head[1] = static_cast<uint32_t>(d_hi);
    head[2] = static_cast<uint32_t>(y_half);
    head[3] = start;
    for (int o = d_lo; o <= d_hi; ++o)
      t.words.push_back(std::bit_cast<uint32_t>(gaussian(o, (o < 0 ? down : up) / kHalfPoint)));
    for (int u = -y_half; u <= y_half; ++u) t.words.push_back(std::bit_cast<uint32_t>(gaussian(u, wb / (4 * kHalfPoint))));
  }
  return t;
}

float ScaleAdaptiveTaps::depth_weight(int b, int offset) const {
  const uint32_t* h = &words.at(static_cast<size_t>(b) * kHeaderWords);
  const int lo = static_cast<int32_t>(h[0]), hi = static_cast<int32_t>(h[1]);
  if (offset < lo || offset > hi) return 0.0f;
  return std::bit_cast<float>(words.at(h[3] + (offset - lo)));
}

float ScaleAdaptiveTaps::column_weight(int b, int offset) const {
  const uint32_t* h = &words.at(static_cast<size_t>(b) * kHeaderWords);
  const int lo = static_cast<int32_t>(h[0]), hi = static_cast<int32_t>(h[1]), half = static_cast<int32_t>(h[2]);
  if (offset < -half || offset > half) return 0.0f;
  return std::bit_cast<float>(words.at(h[3] + (hi - lo + 1) + (offset + half)));
}

}  // namespace vkp
