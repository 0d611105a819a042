// The masks of seed 003's histogram slices, all at once: per pixel one word whose bit k says that
// the pixel's depth code lies in slice k.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/depth_slice_layout.h"

namespace vkp::cpu {

// masks[i] bit k = (code 0 < slices[k].lo <= codes[i] <= slices[k].hi) for k < slices.size()
// (at most kMaxSlices), i < pixels; a code 0 pixel is in no slice.
void slice_masks(std::span<const uint8_t> codes, size_t pixels, std::span<const SliceRange> slices,
                 std::span<uint32_t> masks, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
