// The left-right consistency check: a disparity survives only when matching back from the right
// view lands where it started, which removes occlusions and mismatches (both BM and SGM use it).
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/image_layout.h"

namespace vkp::cpu {

// out[p] = v = left[p] when v != 0, xr = x - (v + 8) / 16 >= 0, r = right[y*w + xr] != 0 and
// |v - r| <= max_diff16; else 0 (engine/kernels/backend.h). Padding after the last pixel is written 0.
void disparity_lr_check(std::span<const uint16_t> left, std::span<const uint16_t> right, const ImageShape& shape,
                        int max_diff16, std::span<uint16_t> out, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
