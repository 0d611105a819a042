// Background subtraction, step 1: each pixel against the background model -> label byte
// (kLabelBackground, kLabelShadow, kLabelForeground). Integer fixed point throughout
// (engine/kernels/background_kernels.h), so the shader agrees bit for bit.
//
// Per channel c: d = x*256 - mean (Q8), d4 = (d + 8) >> 4 (Q4, arithmetic shift),
//   outside(c) = d4^2 > max((k2 * var) >> 8, floor2).
// No channel outside -> background. Else shadow when the brightness ratios
//   r = (x << 16) / mean (Q8; only where mean >= min_mean) all lie in [lo, hi] and
//   max(r) - min(r) <= spread, the ratios taken over the 3x3 neighbourhood clipped to the image
//   for grey input (a shadow darkens the background's texture uniformly) and over the three
//   channels of the pixel for colour input (a shadow keeps the chromaticity). Else foreground.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/background_kernels.h"

namespace vkp::cpu {

void background_classify(std::span<const uint8_t> image, std::span<const uint32_t> state,
                         const BackgroundKernelParams& p, std::span<uint8_t> labels, ThreadPool* pool = nullptr);

// The pieces, shared with background_update and the tests.
inline int32_t background_d4(uint32_t x, uint32_t mean) {
  return (static_cast<int32_t>(x << 8) - static_cast<int32_t>(mean) + 8) >> 4;
}
inline bool background_outside(uint32_t x, uint32_t mean, uint32_t var, const BackgroundKernelParams& p) {
  const int32_t d4 = background_d4(x, mean);
  const uint32_t d2 = static_cast<uint32_t>(d4 * d4);
  const uint32_t k_var = (p.k2_q8 * var) >> 8;
  return d2 > (k_var > p.floor2_q8 ? k_var : p.floor2_q8);
}

}  // namespace vkp::cpu
