// Semi-global matching, step 2: costs aggregated along 4 or 8 straight paths (Hirschmüller 2008).
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/sgm_volumes.h"

namespace vkp::cpu {

// The path directions and their scanlines are shared with the shader, so they are defined with
// the kernel's parameters (engine/kernels/sgm_volumes.h); the reference's users still reach
// them as cpu::.
using vkp::kSgmDirections;
using vkp::sgm_line_count;
using vkp::sgm_line_start;
using vkp::SgmDirection;
using vkp::SgmPoint;

// Along each path, L_r(p, d) = C(p, d) + min(L_r(p-r, d), L_r(p-r, d-1) + P1, L_r(p-r, d+1) + P1,
// min_k L_r(p-r, k) + P2) - min_k L_r(p-r, k), with L_r = C at a path's first pixel; then
// sum(p, d) = sum over the paths of L_r(p, d) (uint16; the bound in sgm_volumes.h keeps it exact).
void sgm_aggregate(std::span<const uint8_t> cost, const SgmAggregateParams& params, std::span<uint16_t> sum, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
