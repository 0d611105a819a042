#include "kernels_cpu/stereo_prefilter.h"

#include <algorithm>

namespace vkp::cpu {

void stereo_prefilter(std::span<const uint8_t> image, const ImageShape& s, int cap, std::span<uint8_t> filtered) {
  const int w = s.width, h = s.height;
  auto at = [&](int x, int y) { return static_cast<int>(image[static_cast<size_t>(y) * w + x]); };
  for (int y = 0; y < h; ++y) {
    const int ya = std::max(y - 1, 0), yb = std::min(y + 1, h - 1);
    for (int x = 0; x < w; ++x) {
      const int xl = std::max(x - 1, 0), xr = std::min(x + 1, w - 1);
      const int sx = at(xr, ya) + 2 * at(xr, y) + at(xr, yb) - at(xl, ya) - 2 * at(xl, y) - at(xl, yb);
      filtered[static_cast<size_t>(y) * w + x] = static_cast<uint8_t>(std::clamp(sx, -cap, cap) + cap);
    }
  }
  std::fill(filtered.begin() + static_cast<std::ptrdiff_t>(s.pixels()),
            filtered.begin() + static_cast<std::ptrdiff_t>(gray_bytes(s.pixels())), uint8_t{0});
}

}  // namespace vkp::cpu
