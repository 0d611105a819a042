// Background subtraction, step 2: the running mean and variance learn from the frame, slower
// (or not at all) where the frame's label says shadow or foreground (selective update).
//
// Per pixel and channel, with alpha = alpha_bg where label == kLabelBackground else alpha_fg:
//   d = x*256 - mean;  mean += (alpha * d + 2048) >> 12
//   d4 = (d + 8) >> 4; s = min(d4^2, var_max)
//   var = clamp(var + ((alpha * (s - var) + 2048) >> 12), var_min, var_max)
// (int32 arithmetic, arithmetic right shifts; d, s and var taken before the mean moves).
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/background_kernels.h"

namespace vkp::cpu {

void background_update(std::span<const uint8_t> image, std::span<const uint8_t> labels,
                       const BackgroundKernelParams& p, std::span<uint32_t> state, ThreadPool* pool = nullptr);

// The state a single background image gives: mean = x*256, var = var0 (Q8), for every channel.
void background_initial_state(std::span<const uint8_t> image, size_t values, uint32_t var0_q8,
                              std::span<uint32_t> state);

}  // namespace vkp::cpu
