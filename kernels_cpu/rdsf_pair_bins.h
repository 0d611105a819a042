// The RDSF trainer's per-boost precomputation (engine/kernels/rdsf_kernels.h, PairBinsParams):
// for every listed rectangle pair and every sample of a q block, S = Σ_n q_a[n] q_b[n] in uint32
// fixed point, its look-up-table bin min(S / pair_bin_divisor(K), K − 1), and K more for a
// positive sample: the slot of the sample in the pair's 2K-bin weighted histogram. Pair ids
// past the rectangle count are clamped to the last rectangle, as the shader clamps them.
//
// Integer arithmetic (uint32, wrapping) in any order gives the same S, so the shader and this
// agree bit for bit. The loop over samples is plain code the compiler vectorises (q is
// sample-contiguous); pairs are split into contiguous ranges over the pool's threads, which
// changes nothing in the output.
#pragma once
#include <cstdint>
#include <span>

#include "engine/kernels/rdsf_kernels.h"
#include "kernels_cpu/thread_pool.h"

namespace vkp::cpu {

void rdsf_pair_bins(std::span<const uint16_t> q, std::span<const uint32_t> pairs, std::span<const uint8_t> labels,
                    std::span<uint8_t> codes, const rdsf::PairBinsParams& params, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
