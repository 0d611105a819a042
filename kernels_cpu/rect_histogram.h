// Batched rectangle queries on an integral histogram: the histograms RDSF features compare.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/integral_histogram.h"

namespace vkp::cpu {

// counts[r*bins + b] = number of pixels of bin b in rects[r] clipped to the image (a rectangle
// with x1 < x0 or y1 < y0 after clipping is empty). Clipping, not an error, because on the
// device the rectangles are data: the shader must stay in bounds whatever it is given.
PixelRect clip_rect(const PixelRect& r, const IntegralHistogramShape& shape);
void rect_histogram(std::span<const uint32_t> integral, const IntegralHistogramShape& shape,
                    std::span<const PixelRect> rects, std::span<uint32_t> counts, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
