#include "kernels_cpu/integral_histogram.h"

#include <algorithm>
#include <array>
#include <vector>

#include "engine/kernels/depth_binning.h"
#include "engine/core/error.h"

namespace vkp::cpu {

namespace {
void check_sizes(std::span<const uint8_t> bins, const IntegralHistogramShape& s, std::span<uint32_t> integral) {
  require(s.width > 0 && s.height > 0 && s.bins >= 1 && s.bins <= DepthBinning::kMaxBins && s.step >= 1 &&
              s.step <= IntegralHistogramShape::kMaxStep,
          "integral_histogram: bad shape");
  require(bins.size() >= static_cast<size_t>(s.width) * s.height, "integral_histogram: bins buffer too small");
  require(integral.size() >= s.words(), "integral_histogram: output buffer too small");
}
// Columns [x0, x1) of integral row y (1-based) from the row above and `run`, the row's counts
// left of x0 (updated in place). K = the bin count when known at compile time (0: B at run
// time): with K fixed, the per-pixel add of K words is straight vector code.
template <size_t K>
[[gnu::always_inline]] inline void band_row(const uint8_t* src, const uint32_t* up, uint32_t* row, size_t x0,
                                            size_t x1, size_t B, uint32_t* run) {
  const size_t n = K ? K : B;
  for (size_t x = x0; x < x1; ++x) {
    if (src[x] < n) ++run[src[x]];
    const uint32_t* u = up + (x + 1) * n;
    uint32_t* d = row + (x + 1) * n;
    for (size_t i = 0; i < n; ++i) d[i] = u[i] + run[i];
  }
}

// Compiled for AVX2 and for the baseline, picked at load time (GCC target_clones); the
// integers are the same. 25 bins is seed 001's binning, the shipped model's.
__attribute__((target_clones("avx2", "default"))) void band_rows(std::span<const uint8_t> bins,
                                                                  const IntegralHistogramShape& s,
                                                                  std::span<uint32_t> integral, size_t x0,
                                                                  size_t x1) {
  const size_t B = static_cast<size_t>(s.bins);
  std::array<uint32_t, DepthBinning::kMaxBins> run{};
  for (int y = 1; y <= s.height; ++y) {
    std::fill_n(run.begin(), B, 0u);
    const uint8_t* src = bins.data() + static_cast<size_t>(y - 1) * s.width;
    for (size_t x = 0; x < x0; ++x)
      if (src[x] < B) ++run[src[x]];
    const uint32_t* up = integral.data() + s.cell_offset(0, y - 1);
    uint32_t* row = integral.data() + s.cell_offset(0, y);
    if (x0 == 0) std::fill_n(row, B, 0u);
    if (B == 25)
      band_row<25>(src, up, row, x0, x1, B, run.data());
    else
      band_row<0>(src, up, row, x0, x1, B, run.data());
  }
}

// Step > 1, lattice columns [i0, i1) (1-based cells i0+1 .. i1) of lattice row j: the counts of
// the row band's pixels in each column strip, strip 0 holding the pixels left of the columns.
void count_strips(std::span<const uint8_t> bins, const IntegralHistogramShape& s, int j, size_t i0, size_t i1,
                  std::vector<uint32_t>& strips) {
  const size_t B = static_cast<size_t>(s.bins);
  std::fill(strips.begin(), strips.end(), 0u);
  for (int y = s.pixel_y(j - 1); y < s.pixel_y(j); ++y) {
    const uint8_t* src = bins.data() + static_cast<size_t>(y) * s.width;
    for (size_t k = 0; k <= i1 - i0; ++k) {
      uint32_t* strip = strips.data() + k * B;
      const int x0 = k == 0 ? 0 : s.pixel_x(static_cast<int>(i0 + k - 1)), x1 = s.pixel_x(static_cast<int>(i0 + k));
      for (int x = x0; x < x1; ++x)
        if (src[x] < B) ++strip[src[x]];
    }
  }
}

// Each pixel of a row band is one increment into the strip of its lattice column; the strips'
// running sum along the row, added to the lattice row above, is the integral.
void lattice_rows(std::span<const uint8_t> bins, const IntegralHistogramShape& s, std::span<uint32_t> integral,
                  size_t i0, size_t i1) {
  const size_t B = static_cast<size_t>(s.bins);
  std::vector<uint32_t> strips((i1 - i0 + 1) * B);
  std::array<uint32_t, DepthBinning::kMaxBins> run{};
  for (int j = 1; j <= s.lattice_height(); ++j) {
    count_strips(bins, s, j, i0, i1, strips);
    const uint32_t* up = integral.data() + s.cell_offset(0, j - 1);
    uint32_t* row = integral.data() + s.cell_offset(0, j);
    if (i0 == 0) std::fill_n(row, B, 0u);
    std::copy_n(strips.begin(), B, run.begin());
    for (size_t k = 1; k <= i1 - i0; ++k) {
      const size_t cell = (i0 + k) * B;
      for (size_t b = 0; b < B; ++b) {
        run[b] += strips[k * B + b];
        row[cell + b] = up[cell + b] + run[b];
      }
    }
  }
}

}  // namespace

void integral_histogram_reference(std::span<const uint8_t> bins, const IntegralHistogramShape& s,
                                  std::span<uint32_t> integral) {
  check_sizes(bins, s, integral);
  // By the definition at every pixel edge, then the lattice's cells picked out of it.
  IntegralHistogramShape full = s;
  full.step = 1;
  std::vector<uint32_t> all(full.words());
  auto at = [&](int x, int y, int b) -> uint32_t& { return all[full.cell_offset(x, y) + b]; };
  for (int b = 0; b < s.bins; ++b) {
    for (int x = 0; x <= s.width; ++x) at(x, 0, b) = 0;
    for (int y = 1; y <= s.height; ++y) {
      at(0, y, b) = 0;
      for (int x = 1; x <= s.width; ++x) {
        const uint32_t hit = bins[static_cast<size_t>(y - 1) * s.width + (x - 1)] == b ? 1u : 0u;
        at(x, y, b) = at(x - 1, y, b) + at(x, y - 1, b) - at(x - 1, y - 1, b) + hit;
      }
    }
  }
  for (int j = 0; j <= s.lattice_height(); ++j)
    for (int i = 0; i <= s.lattice_width(); ++i)
      for (int b = 0; b < s.bins; ++b) integral[s.cell_offset(i, j) + b] = at(s.pixel_x(i), s.pixel_y(j), b);
}

void integral_histogram(std::span<const uint8_t> bins, const IntegralHistogramShape& s,
                        std::span<uint32_t> integral, ThreadPool* pool) {
  check_sizes(bins, s, integral);
  const size_t B = static_cast<size_t>(s.bins);
  std::fill_n(integral.begin(), s.row_cells() * B, 0u);
  // Split over bands of columns: a cell needs the cell above it (in its own band) and the row's
  // running count, which a band recounts from the pixels left of it, so bands share nothing.
  if (s.step == 1)
    parallel_for(pool, static_cast<size_t>(s.width), 16,
                 [&](size_t x0, size_t x1) { band_rows(bins, s, integral, x0, x1); });
  else
    parallel_for(pool, static_cast<size_t>(s.lattice_width()), 8,
                 [&](size_t i0, size_t i1) { lattice_rows(bins, s, integral, i0, i1); });
}

}  // namespace vkp::cpu
