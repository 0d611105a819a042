#include "kernels_cpu/integral_histogram.h"

#include <algorithm>
#include <array>

#include "engine/kernels/depth_binning.h"
#include "engine/core/error.h"

namespace vkp::cpu {

namespace {
void check_sizes(std::span<const uint8_t> bins, const IntegralHistogramShape& s, std::span<uint32_t> integral) {
  require(s.width > 0 && s.height > 0 && s.bins >= 1 && s.bins <= DepthBinning::kMaxBins,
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

}  // namespace

void integral_histogram_reference(std::span<const uint8_t> bins, const IntegralHistogramShape& s,
                                  std::span<uint32_t> integral) {
  check_sizes(bins, s, integral);
  auto at = [&](int x, int y, int b) -> uint32_t& { return integral[s.cell_offset(x, y) + b]; };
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
}

void integral_histogram(std::span<const uint8_t> bins, const IntegralHistogramShape& s,
                        std::span<uint32_t> integral, ThreadPool* pool) {
  check_sizes(bins, s, integral);
  const size_t B = static_cast<size_t>(s.bins);
  std::fill_n(integral.begin(), s.row_cells() * B, 0u);
  // Split over bands of columns: a cell needs the cell above it (in its own band) and the row's
  // running count, which a band recounts from the pixels left of it, so bands share nothing.
  parallel_for(pool, static_cast<size_t>(s.width), 16,
               [&](size_t x0, size_t x1) { band_rows(bins, s, integral, x0, x1); });
}

}  // namespace vkp::cpu
