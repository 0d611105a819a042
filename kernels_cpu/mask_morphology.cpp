#include "kernels_cpu/mask_morphology.h"

#include <algorithm>

#include "engine/error.h"

namespace vkp::cpu {

void mask_morphology(std::span<const uint8_t> src, const MorphologyParams& p, std::span<uint8_t> dst) {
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

}  // namespace vkp::cpu
