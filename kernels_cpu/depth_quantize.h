// Depth quantisation into histogram bins, the first step of seed 001's depth histograms.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/depth_binning.h"

namespace vkp::cpu {

// The rule, written as plainly as possible: the largest i with edges[i] <= z, if z is a
// reading (finite, > 0) inside [edges[0], edges[bins]); kNoBin otherwise.
uint8_t depth_bin_reference(float z, std::span<const float> edges);

// The same rule, fast: an estimate from (z - edges[0]) / width corrected against the edges,
// which is what the shader does too. Every comparison is against the same host-computed
// edges, so the result is bit-identical to the reference whatever the rounding of the estimate.
uint8_t depth_bin(float z, std::span<const float> edges, float inv_bin_m);

// bins[i] = depth_bin(depth[i]) for i < depth.size(); bins[depth.size() .. bins.size()) = kNoBin
// (the padding up to a multiple of 4 bytes).
void depth_quantize(std::span<const float> depth, const DepthBinning& binning, std::span<uint8_t> bins, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
