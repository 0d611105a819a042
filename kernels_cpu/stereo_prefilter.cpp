#include "kernels_cpu/stereo_prefilter.h"

#include <algorithm>

namespace vkp::cpu {

namespace {

uint8_t response(int sx, int cap) { return static_cast<uint8_t>(std::clamp(sx, -cap, cap) + cap); }

// One row: rows a, m, b are y-1, y, y+1 (clamped). The interior runs without clamping (and
// vectorises); the two edge pixels clamp x.
void filter_row(const uint8_t* a, const uint8_t* m, const uint8_t* b, int w, int cap, uint8_t* out) {
  auto sx = [&](int xl, int xr) { return a[xr] + 2 * m[xr] + b[xr] - a[xl] - 2 * m[xl] - b[xl]; };
  for (int x = 1; x < w - 1; ++x) out[x] = response(sx(x - 1, x + 1), cap);
  out[0] = response(sx(0, std::min(1, w - 1)), cap);
  if (w > 1) out[w - 1] = response(sx(w - 2, w - 1), cap);
}

}  // namespace

void stereo_prefilter(std::span<const uint8_t> image, const ImageShape& s, int cap, std::span<uint8_t> filtered, ThreadPool* pool) {
  const int w = s.width, h = s.height;
  auto row = [&](int y) { return image.data() + static_cast<size_t>(y) * w; };
  parallel_for(pool, static_cast<size_t>(h), rows_grain(w), [&](size_t y0, size_t y1) {
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y)
      filter_row(row(std::max(y - 1, 0)), row(y), row(std::min(y + 1, h - 1)), w, cap,
                 filtered.data() + static_cast<size_t>(y) * w);
  });
  std::fill(filtered.begin() + static_cast<std::ptrdiff_t>(s.pixels()),
            filtered.begin() + static_cast<std::ptrdiff_t>(gray_bytes(s.pixels())), uint8_t{0});
}

}  // namespace vkp::cpu
