#include "kernels_cpu/disparity_lr_check.h"

#include <algorithm>
#include <cstdlib>

namespace vkp::cpu {

void disparity_lr_check(std::span<const uint16_t> left, std::span<const uint16_t> right, const ImageShape& s,
                        int max_diff16, std::span<uint16_t> out, ThreadPool* pool) {
  parallel_for(pool, static_cast<size_t>(s.height), rows_grain(s.width), [&](size_t y0, size_t y1) {
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y)
      for (int x = 0; x < s.width; ++x) {
        const size_t p = static_cast<size_t>(y) * s.width + x;
        const int v = left[p];
        const int xr = x - (v + 8) / 16;
        bool keep = v != 0 && xr >= 0;
        if (keep) {
          const int r = right[static_cast<size_t>(y) * s.width + xr];
          keep = r != 0 && std::abs(v - r) <= max_diff16;
        }
        out[p] = keep ? static_cast<uint16_t>(v) : uint16_t{0};
      }
  });
  const size_t padded = disparity_bytes(s.pixels()) / sizeof(uint16_t);
  std::fill(out.begin() + static_cast<std::ptrdiff_t>(s.pixels()), out.begin() + static_cast<std::ptrdiff_t>(padded),
            uint16_t{0});
}

}  // namespace vkp::cpu
