#include "kernels_cpu/mask_despeckle.h"

#include <algorithm>

#include "engine/core/error.h"

namespace vkp::cpu {

void mask_despeckle(std::span<const uint8_t> src, const DespeckleParams& p, std::span<uint8_t> dst, ThreadPool* pool) {
  const int w = p.shape.width, h = p.shape.height;
  const size_t pixels = p.shape.pixels();
  require(src.size() >= pixels && dst.size() >= gray_bytes(pixels), "mask_despeckle: buffers smaller than the image");
  auto set = [&](int x, int y) { return src[static_cast<size_t>(y) * w + x] == kLabelForeground; };
  parallel_for(pool, static_cast<size_t>(h), rows_grain(w), [&](size_t y0, size_t y1) {
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y)
      for (int x = 0; x < w; ++x) {
        int neighbours = 0;
        if (set(x, y))
          for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, h - 1); ++ny)
            for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, w - 1); ++nx)
              neighbours += (nx != x || ny != y) && set(nx, ny);
        dst[static_cast<size_t>(y) * w + x] = set(x, y) && neighbours >= p.min_neighbours ? kLabelForeground : 0;
      }
  });
  std::fill(dst.begin() + static_cast<std::ptrdiff_t>(pixels), dst.begin() + static_cast<std::ptrdiff_t>(gray_bytes(pixels)),
            uint8_t{0});
}

}  // namespace vkp::cpu
