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
                        std::span<uint32_t> integral) {
  check_sizes(bins, s, integral);
  const size_t B = static_cast<size_t>(s.bins);
  std::fill_n(integral.begin(), s.row_cells() * B, 0u);
  std::array<uint32_t, DepthBinning::kMaxBins> run{};
  for (int y = 1; y <= s.height; ++y) {
    std::fill_n(run.begin(), B, 0u);
    const uint8_t* src = bins.data() + static_cast<size_t>(y - 1) * s.width;
    const uint32_t* up = integral.data() + s.cell_offset(0, y - 1);
    uint32_t* row = integral.data() + s.cell_offset(0, y);
    std::fill_n(row, B, 0u);
    for (int x = 0; x < s.width; ++x) {
      if (src[x] < B) ++run[src[x]];
      const uint32_t* u = up + (x + 1) * B;
      uint32_t* d = row + (x + 1) * B;
      for (size_t i = 0; i < B; ++i) d[i] = u[i] + run[i];
    }
  }
}

}  // namespace vkp::cpu
