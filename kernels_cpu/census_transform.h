// Census transform: each pixel's 8-bit neighbourhood reduced to which neighbours are darker.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/census.h"
#include "engine/kernels/image_layout.h"

namespace vkp::cpu {

// codes[2p], codes[2p+1] for pixel p = y*width + x: bit k (0..61; bits 0..31 in the first word,
// 32..61 in the second, bits 62 and 63 zero) is 1 when the k-th neighbour is strictly darker
// than the centre. Neighbours are taken row by row, top to bottom and left to right, over the
// 9x7 window centred on (x, y), skipping the centre: k = 0 is (x-4, y-3), k = 30 is (x-1, y),
// k = 31 is (x+1, y). Outside the image the nearest edge pixel stands in (clamped coordinates),
// so border codes compare against real grey levels rather than a made-up constant.
void census_transform(std::span<const uint8_t> image, const ImageShape& shape, std::span<uint32_t> codes, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
