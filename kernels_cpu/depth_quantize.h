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

// bins[i] = depth_bin_reference(depth[i]), counted a block of pixels at a time (vector code),
// for i < depth.size(); bins[depth.size() .. bins.size()) = kNoBin (the padding up to a multiple of 4 bytes).
void depth_quantize(std::span<const float> depth, const DepthBinning& binning, std::span<uint8_t> bins, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
