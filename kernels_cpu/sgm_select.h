// Semi-global matching, step 3: each view's disparity from the aggregated sums (winner takes all).
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/sgm_volumes.h"

namespace vkp::cpu {

// Left view, pixel p: d* = the smallest d with the least sum S(p, d). No match (0) when some d
// with |d - d*| > 1 has S(p, d) * (100 - uniqueness) < S(p, d*) * 100. Otherwise
// round(16 * d*) plus a parabola's sub-pixel offset through S(d*-1), S(d*), S(d*+1) where both
// neighbours exist: off = sign(n) * ((|n| + q) / (2q)) with n = 16 (S(d*-1) - S(d*+1)) and
// q = max(S(d*-1) + S(d*+1) - 2 S(d*), 1), integer division, so off is in [-8, 8] and rounds
// half away from zero (the same integers on every backend). d* = 0 reads as no match (0).
uint16_t sgm_left_disparity(std::span<const uint16_t> sums, int uniqueness);

// Right view, pixel (x, y): the smallest d with the least S((x + d, y), d) over the d that stay
// in the image, as 16 d (integer: it only serves the left-right check).
uint16_t sgm_right_disparity(std::span<const uint16_t> sum, const SgmSelectParams& params, int x, int y);

// Both maps, uint16 per pixel (disparity_bytes each); the right one only when `right` is not empty.
void sgm_select(std::span<const uint16_t> sum, const SgmSelectParams& params, std::span<uint16_t> left,
                std::span<uint16_t> right, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
