// The histogram of seed 003's depth codes (kernels_cpu/depth_slice_codes.h): how many pixels hold
// each code, code 0 (no reading, out of range) counted in bin 0.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/depth_slice_layout.h"

namespace vkp::cpu {

// histogram: kSliceBins counts, written whole, of codes[0, pixels).
void slice_histogram(std::span<const uint8_t> codes, size_t pixels, std::span<uint32_t> histogram,
                     ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
