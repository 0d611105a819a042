// How the Y-D plane of seed 002 sits in buffers, and the per-disparity tables its kernels read:
// the row limit of eq. 8 and the scale-adaptive filter taps of eqs. 12-16. Both backends read the
// same tables, so the histogram agrees bit for bit and the filter differs only by float rounding.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/kernels/image_layout.h"

namespace vkp {

struct YdParams;

// The plane has one row per disparity bin and one column per image column: cell (bin b, column y)
// is word b * columns + y (uint32 counts P, or float Psi / Psi-hat). Bin b holds disparities
// within half a bin of b / bins_per_pixel: the uint16 map value v (= round(16 d)) goes to bin
// (v + s/2) >> log2(s), s = 16 / bins_per_pixel. v = 0 (no match) and bins past the last are
// dropped; bin 0 (d < half a bin: beyond any range of interest) never counts.
struct YdPlaneShape {
  int columns = 0;
  int bins = 0;
  int bins_per_pixel = 4;

  size_t cells() const { return static_cast<size_t>(columns) * static_cast<size_t>(bins); }
  size_t bytes() const { return cells() * 4; }
  int shift() const;  // log2(16 / bins_per_pixel)
  double disparity_of_bin(int b) const { return static_cast<double>(b) / bins_per_pixel; }
  int bin_of_value(uint16_t v) const { return (v + ((1 << shift()) >> 1)) >> shift(); }
  // Throws Error unless columns, bins > 0 and bins_per_pixel is 1, 2, 4, 8 or 16.
  void validate() const;
};

// A plane covering disparities [0, max_disparity] px for an image `width` columns wide.
YdPlaneShape yd_plane_shape(int width, double max_disparity, int bins_per_pixel = 4);

// Per bin, the first image row that counts (eq. 8): ceil(z_h(d)) clamped to [0, image height];
// bin 0 gets the image height (nothing counts).
std::vector<int32_t> yd_row_limits(const YdParams& params, const YdPlaneShape& shape);

// The scale-adaptive filter as a table of 32-bit words. Per bin b, 4 words at 4 b:
//   d_lo (int, <= 0), d_hi (int, >= 0): the depth taps span bins b + d_lo .. b + d_hi (eq. 14),
//   y_half: the column taps span -y_half .. y_half (eq. 16, w_gamma = floor(w_b(d) / 4)),
//   start: the word where this bin's weights begin: d_hi - d_lo + 1 depth weights G_d (eq. 12),
//   then 2 y_half + 1 column weights G_y (eq. 15), as float bits.
struct ScaleAdaptiveTaps {
  static constexpr int kHeaderWords = 4;
  std::vector<uint32_t> words;
  int bins = 0;
  // Convenience views of bin b's weights, for tests and docs.
  float depth_weight(int b, int offset) const;
  float column_weight(int b, int offset) const;
};
ScaleAdaptiveTaps scale_adaptive_taps(const YdParams& params, const YdPlaneShape& shape);

}  // namespace vkp
