// Seed 003's conversion of depth to 8 bits over [near, far] (eq. 1), the first step of its depth
// slices (engine/kernels/depth_slice_layout.h has the arithmetic).
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/depth_slice_layout.h"

namespace vkp::cpu {

// codes[i] = depth_slice_code(depth[i]) for i < p.image.pixels(); the padding up to gray_bytes is 0.
void depth_slice_codes(std::span<const float> depth, const DepthSliceParams& p, std::span<uint8_t> codes,
                       ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
