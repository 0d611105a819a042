#include "kernels_cpu/mask_morphology.h"

#include <algorithm>
#include <vector>

#include "engine/core/error.h"

namespace vkp::cpu {

void mask_morphology_reference(std::span<const uint8_t> src, const MorphologyParams& p, std::span<uint8_t> dst) {
  const int w = p.shape.width, h = p.shape.height, r = p.radius;
  const size_t pixels = p.shape.pixels();
  require(src.size() >= pixels && dst.size() >= gray_bytes(pixels), "mask_morphology: buffers smaller than the image");
  const bool erode = p.op == MorphologyOp::kErode;
  const int rx = p.axis == MorphologyAxis::kRows ? r : 0, ry = p.axis == MorphologyAxis::kColumns ? r : 0;
  // Erode: set unless some window pixel is unset. Dilate: unset unless some pixel is set.
  // Either way the first window pixel that differs from `erode` decides.
  auto window = [&](int x, int y) {
    for (int ny = std::max(y - ry, 0); ny <= std::min(y + ry, h - 1); ++ny)
      for (int nx = std::max(x - rx, 0); nx <= std::min(x + rx, w - 1); ++nx)
        if ((src[static_cast<size_t>(ny) * w + nx] == kLabelForeground) != erode) return !erode;
    return erode;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) dst[static_cast<size_t>(y) * w + x] = window(x, y) ? kLabelForeground : 0;
  std::fill(dst.begin() + static_cast<std::ptrdiff_t>(pixels), dst.begin() + static_cast<std::ptrdiff_t>(gray_bytes(pixels)),
            uint8_t{0});
}

void mask_morphology(std::span<const uint8_t> src, const MorphologyParams& p, std::span<uint8_t> dst, ThreadPool* pool) {
  const int w = p.shape.width, h = p.shape.height, r = p.radius;
  const size_t pixels = p.shape.pixels();
  require(src.size() >= pixels && dst.size() >= gray_bytes(pixels), "mask_morphology: buffers smaller than the image");
  const bool erode = p.op == MorphologyOp::kErode, rows = p.axis == MorphologyAxis::kRows;
  // A "line" is a row (rows pass) or a column (columns pass): n pixels `step` apart.
  const int lines = rows ? h : w, n = rows ? w : h;
  const size_t step = rows ? 1 : static_cast<size_t>(w), line_step = rows ? static_cast<size_t>(w) : 1;
  parallel_for(pool, static_cast<size_t>(lines), rows_grain(n), [&](size_t l0, size_t l1) {
    std::vector<int> prefix(static_cast<size_t>(n) + 1);
    for (size_t l = l0; l < l1; ++l) {
      const size_t start = l * line_step;
      for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + (src[start + i * step] == kLabelForeground);
      for (int i = 0; i < n; ++i) {
        const int lo = std::max(i - r, 0), hi = std::min(i + r, n - 1);
        const int set = prefix[hi + 1] - prefix[lo];
        const bool on = erode ? set == hi - lo + 1 : set > 0;
        dst[start + i * step] = on ? kLabelForeground : 0;
      }
    }
  });
  std::fill(dst.begin() + static_cast<std::ptrdiff_t>(pixels), dst.begin() + static_cast<std::ptrdiff_t>(gray_bytes(pixels)),
            uint8_t{0});
}

}  // namespace vkp::cpu
