#include "kernels_cpu/scale_adaptive_filter.h"

#include <algorithm>
#include <bit>
#include <string>

#include "engine/core/error.h"

namespace vkp::cpu {

namespace {

// Index arithmetic is uint32, wrapping as in the shader, so that even a corrupt table reads the
// same words on both backends.
struct BinTaps {
  int d_lo, d_hi, y_half;
  uint32_t start;
};

BinTaps bin_taps(std::span<const uint32_t> taps, int b) {
  const uint32_t h = static_cast<uint32_t>(b) * ScaleAdaptiveTaps::kHeaderWords;
  return {static_cast<int32_t>(tap_word(taps, h)), static_cast<int32_t>(tap_word(taps, h + 1)),
          static_cast<int32_t>(tap_word(taps, h + 2)), tap_word(taps, h + 3)};
}

float weight(std::span<const uint32_t> taps, uint32_t index) { return std::bit_cast<float>(tap_word(taps, index)); }

void check(size_t in, size_t out, const YdPlaneShape& plane, const char* kernel) {
  require(in >= plane.cells() && out >= plane.cells(), std::string(kernel) + ": plane buffer too small");
}

}  // namespace

// Both passes loop tap-outer, cell-inner: each cell still adds its taps in increasing offset
// (the order the shaders use, so the sums are the same), but neighbouring cells are independent
// and the compiler vectorises across them.
void scale_adaptive_filter_depth(std::span<const uint32_t> histogram, std::span<const uint32_t> taps,
                                 const YdPlaneShape& plane, std::span<float> psi, ThreadPool* pool) {
  check(histogram.size(), psi.size(), plane, "scale_adaptive_filter_depth");
  const size_t C = static_cast<size_t>(plane.columns);
  parallel_for(pool, static_cast<size_t>(plane.bins), rows_grain(plane.columns), [&](size_t b0, size_t b1) {
    for (int b = static_cast<int>(b0); b < static_cast<int>(b1); ++b) {
      const BinTaps t = bin_taps(taps, b);
      float* out = psi.data() + static_cast<size_t>(b) * C;
      std::fill_n(out, C, 0.0f);
      // Offsets clipped to the plane: taps outside it read zero.
      const int first = std::max(t.d_lo, -b), last = std::min(t.d_hi, plane.bins - 1 - b);
      for (int o = first; o <= last; ++o) {
        const float w = weight(taps, t.start + static_cast<uint32_t>(o) - static_cast<uint32_t>(t.d_lo));
        const uint32_t* in = histogram.data() + static_cast<size_t>(b + o) * C;
        for (size_t y = 0; y < C; ++y) out[y] += static_cast<float>(in[y]) * w;
      }
    }
  });
}

void scale_adaptive_filter_columns(std::span<const float> psi, std::span<const uint32_t> taps,
                                   const YdPlaneShape& plane, std::span<float> psi_hat, ThreadPool* pool) {
  check(psi.size(), psi_hat.size(), plane, "scale_adaptive_filter_columns");
  const int C = plane.columns;
  parallel_for(pool, static_cast<size_t>(plane.bins), rows_grain(C), [&](size_t b0, size_t b1) {
    for (int b = static_cast<int>(b0); b < static_cast<int>(b1); ++b) {
      const BinTaps t = bin_taps(taps, b);
      const uint32_t start = t.start + static_cast<uint32_t>(t.d_hi) - static_cast<uint32_t>(t.d_lo) + 1u;
      const float* row = psi.data() + static_cast<size_t>(b) * C;
      float* out = psi_hat.data() + static_cast<size_t>(b) * C;
      std::fill_n(out, C, 0.0f);
      if (t.y_half < 0) continue;  // a corrupt table: no taps, as in the shader
      // Tap u reaches the cells y with 0 <= y + u < C; offsets beyond the plane's width reach none.
      const int half = std::min(t.y_half, C - 1);
      for (int u = -half; u <= half; ++u) {
        const float w = weight(taps, start + static_cast<uint32_t>(u) + static_cast<uint32_t>(t.y_half));
        const int y0 = std::max(0, -u), y1 = std::min(C, C - u);
        for (int y = y0; y < y1; ++y) out[y] += row[y + u] * w;
      }
    }
  });
}

}  // namespace vkp::cpu
