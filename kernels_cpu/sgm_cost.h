// Semi-global matching, step 1: the matching cost of every pixel at every disparity.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/sgm_volumes.h"

namespace vkp::cpu {

// cost[(y*W + x)*D + d] = Hamming distance between the census codes (census_transform) of left
// pixel (x, y) and right pixel (max(x - d, 0), y): 0..62. Where x - d falls off the image the
// right view's first column stands in, the same clamping the census uses at borders, so the
// strip that no right pixel can match gets costs from real codes rather than a made-up value.
void sgm_cost(std::span<const uint32_t> census_left, std::span<const uint32_t> census_right,
              const SgmCostParams& params, std::span<uint8_t> cost, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
