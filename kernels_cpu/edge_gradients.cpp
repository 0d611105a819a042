#include "kernels_cpu/edge_gradients.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "engine/core/error.h"

namespace vkp::cpu {

uint32_t integer_sqrt(uint32_t v) {
  // Below 2^24 the float holds v exactly and its sqrt is within one of the answer.
  uint32_t r = static_cast<uint32_t>(std::sqrt(static_cast<float>(v)));
  while (r * r > v) --r;
  while ((r + 1) * (r + 1) <= v) ++r;
  return r;
}

void edge_gradients(std::span<const uint8_t> image, std::span<const uint8_t> mask, const ImageShape& shape,
                    std::span<uint16_t> vertical, std::span<uint16_t> horizontal, ThreadPool* pool) {
  const size_t n = shape.pixels();
  require(image.size() >= n && vertical.size() >= n && horizontal.size() >= n && (mask.empty() || mask.size() >= n),
          "edge_gradients: buffer too small");
  const int w = shape.width, h = shape.height;
  const auto at = [&](int x, int y) { return static_cast<int>(image[static_cast<size_t>(y) * w + x]); };
  const auto near_mask = [&](int x, int y) {
    if (mask.empty()) return true;
    for (int yy = std::max(y - 1, 0); yy <= std::min(y + 1, h - 1); ++yy)
      for (int xx = std::max(x - 1, 0); xx <= std::min(x + 1, w - 1); ++xx)
        if (mask[static_cast<size_t>(yy) * w + xx] != 0) return true;
    return false;
  };
  parallel_for(pool, static_cast<size_t>(h), 16, [&](size_t y0, size_t y1) {
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
      const int up = std::max(y - 1, 0), down = std::min(y + 1, h - 1);
      for (int x = 0; x < w; ++x) {
        const int gi = at(std::min(x + 1, w - 1), y) - at(std::max(x - 1, 0), y);
        const int gj = at(x, down) - at(x, up);
        const uint16_t m = near_mask(x, y) ? static_cast<uint16_t>(integer_sqrt(static_cast<uint32_t>(gi * gi + gj * gj))) : 0;
        const bool is_vertical_edge = std::abs(gj) <= std::abs(gi);
        const size_t i = static_cast<size_t>(y) * w + x;
        vertical[i] = is_vertical_edge ? m : 0;
        horizontal[i] = is_vertical_edge ? 0 : m;
      }
    }
  });
}

}  // namespace vkp::cpu
