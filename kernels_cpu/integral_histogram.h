// Integral histograms of quantised depth (layout: engine/kernels/integral_histogram.h).
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/integral_histogram.h"

namespace vkp::cpu {

// Plain definition, one bin at a time: I(x,y) = I(x-1,y) + I(x,y-1) - I(x-1,y-1) + [bin(x,y) = b].
// Slow; the tests hold the fast kernel and the shaders to it.
void integral_histogram_reference(std::span<const uint8_t> bins, const IntegralHistogramShape& shape,
                                  std::span<uint32_t> integral);

// One pass: a running per-bin count along the row added to the row above, so each cell is
// written once and the inner loop over bins vectorises. Bins >= shape.bins count nowhere.
void integral_histogram(std::span<const uint8_t> bins, const IntegralHistogramShape& shape,
                        std::span<uint32_t> integral, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
