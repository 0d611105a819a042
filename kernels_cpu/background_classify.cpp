#include "kernels_cpu/background_classify.h"

#include <algorithm>

#include "engine/core/error.h"

namespace vkp::cpu {

namespace {

// Running min/max of the brightness ratios of one shadow test; `ok` turns false as soon as a
// ratio is undefined (background too dark) or out of [lo, hi].
struct RatioRange {
  uint32_t lo = ~0u, hi = 0;
  bool ok = true;
  void add(uint32_t x, uint32_t mean, const BackgroundKernelParams& p) {
    if (mean < p.shadow_min_mean_q8) {
      ok = false;
      return;
    }
    const uint32_t r = (x << 16) / mean;
    if (r < p.shadow_lo_q8 || r > p.shadow_hi_q8) ok = false;
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  bool shadow(const BackgroundKernelParams& p) const { return ok && hi - lo <= p.shadow_spread_q8; }
};

uint32_t mean_at(std::span<const uint32_t> state, size_t i) { return state[i * kBackgroundStateWords]; }
uint32_t var_at(std::span<const uint32_t> state, size_t i) { return state[i * kBackgroundStateWords + 1]; }

uint8_t classify_grey(std::span<const uint8_t> image, std::span<const uint32_t> state, const BackgroundKernelParams& p,
                      int x, int y) {
  const int w = p.shape.width, h = p.shape.height;
  const size_t i = static_cast<size_t>(y) * w + x;
  if (!background_outside(image[i], mean_at(state, i), var_at(state, i), p)) return kLabelBackground;
  RatioRange range;
  for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, h - 1); ++ny)
    for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, w - 1); ++nx) {
      const size_t n = static_cast<size_t>(ny) * w + nx;
      range.add(image[n], mean_at(state, n), p);
    }
  return range.shadow(p) ? kLabelShadow : kLabelForeground;
}

uint8_t classify_colour(std::span<const uint8_t> image, std::span<const uint32_t> state,
                        const BackgroundKernelParams& p, size_t pixel) {
  const size_t C = static_cast<size_t>(p.channels);
  bool outside = false;
  RatioRange range;
  for (size_t c = 0; c < C; ++c) {
    const size_t i = pixel * C + c;
    outside = outside || background_outside(image[i], mean_at(state, i), var_at(state, i), p);
    range.add(image[i], mean_at(state, i), p);
  }
  if (!outside) return kLabelBackground;
  return range.shadow(p) ? kLabelShadow : kLabelForeground;
}

}  // namespace

void background_classify(std::span<const uint8_t> image, std::span<const uint32_t> state,
                         const BackgroundKernelParams& p, std::span<uint8_t> labels, ThreadPool* pool) {
  const size_t pixels = p.shape.pixels();
  const size_t C = static_cast<size_t>(p.channels);
  require(image.size() >= pixels * C && state.size() >= pixels * C * kBackgroundStateWords &&
              labels.size() >= gray_bytes(pixels),
          "background_classify: buffers smaller than the image");
  parallel_for(pool, static_cast<size_t>(p.shape.height), rows_grain(p.shape.width), [&](size_t y0, size_t y1) {
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y)
      for (int x = 0; x < p.shape.width; ++x) {
        const size_t i = static_cast<size_t>(y) * p.shape.width + x;
        labels[i] = C == 1 ? classify_grey(image, state, p, x, y) : classify_colour(image, state, p, i);
      }
  });
  // The word padding is part of the output, so that whole buffers compare equal.
  std::fill(labels.begin() + static_cast<std::ptrdiff_t>(pixels), labels.begin() + static_cast<std::ptrdiff_t>(gray_bytes(pixels)),
            uint8_t{0});
}

}  // namespace vkp::cpu
