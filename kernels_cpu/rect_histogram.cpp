#include "kernels_cpu/rect_histogram.h"

#include <algorithm>

#include "engine/core/error.h"

namespace vkp::cpu {

PixelRect clip_rect(const PixelRect& r, const IntegralHistogramShape& s) {
  PixelRect c;
  c.x0 = std::clamp(r.x0, 0, s.width);
  c.y0 = std::clamp(r.y0, 0, s.height);
  c.x1 = std::clamp(r.x1, c.x0, s.width);
  c.y1 = std::clamp(r.y1, c.y0, s.height);
  return c;
}

void rect_histogram(std::span<const uint32_t> integral, const IntegralHistogramShape& shape,
                    std::span<const PixelRect> rects, std::span<uint32_t> counts, ThreadPool* pool) {
  const size_t B = static_cast<size_t>(shape.bins);
  require(counts.size() >= rects.size() * B, "rect_histogram: counts buffer too small");
  const IntegralHistogramView view(shape, integral.first(shape.words()));
  parallel_for(pool, rects.size(), 256, [&](size_t first, size_t end) {
    for (size_t r = first; r < end; ++r) view.rect_counts(clip_rect(rects[r], shape), counts.subspan(r * B, B));
  });
}

}  // namespace vkp::cpu
