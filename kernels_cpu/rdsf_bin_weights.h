// The RDSF trainer's per-round search (engine/kernels/rdsf_kernels.h, BinWeightsParams): for every
// pair, the sum of the samples' integer weights per code (bin and label) that rdsf_pair_bins
// wrote, i.e. the W±_k of Real AdaBoost in fixed point. uint32 sums wrap, so any order of
// addition, the shader's atomics included, gives the same result; pairs are split into contiguous
// ranges over the pool's threads, which changes nothing in the output.
#pragma once
#include <cstdint>
#include <span>

#include "engine/kernels/rdsf_kernels.h"
#include "kernels_cpu/thread_pool.h"

namespace vkp::cpu {

void rdsf_bin_weights(std::span<const uint8_t> codes, std::span<const uint32_t> weights, std::span<uint32_t> sums,
                      const rdsf::BinWeightsParams& params, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
