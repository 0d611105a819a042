#include "kernels_cpu/slice_masks.h"

#include <algorithm>
#include <array>

#include "engine/core/error.h"

namespace vkp::cpu {

void slice_masks(std::span<const uint8_t> codes, size_t pixels, std::span<const SliceRange> slices,
                 std::span<uint32_t> masks, ThreadPool* pool) {
  require(slices.size() <= static_cast<size_t>(kMaxSlices), "slice_masks: more than 32 slices");
  require(codes.size() >= pixels && masks.size() >= pixels, "slice_masks: buffer too small");
  // The word of every code, once: a table lookup per pixel.
  const std::array<uint32_t, kSliceBins> word = slice_words(slices);
  const auto body = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) masks[i] = word[codes[i]];
  };
  if (pool != nullptr)
    pool->parallel_for(pixels, 65536, body);
  else
    body(0, pixels);
}

}  // namespace vkp::cpu
