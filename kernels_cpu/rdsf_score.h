// RDSF scoring of windows (seed 001 eqs. 1, 2, 5, 6, 9-11): for each window, each weak
// classifier's rectangle pair -> depth histograms from the integral histogram -> Bhattacharyya
// coefficient S -> interpolated look-up table -> optionally weighted by (1 - occlusion rate) ->
// running sum, stopped by the soft cascade.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/integral_histogram.h"
#include "engine/kernels/rdsf_kernels.h"
#include "engine/rdsf/rdsf_model.h"  // the packed model and lut_value, which define the scores

namespace vkp::cpu {

// Bhattacharyya coefficient of two count histograms, each normalised to sum 1 (eqs. 1-2),
// in the exact operation order the shader uses: Σ sqrt(a_b·b_b) / sqrt(A·B), the sum as eight
// lanes (bin i in lane i mod 8) added in a fixed tree; 0 if either is empty.
float bhattacharyya(std::span<const uint32_t> a, std::span<const uint32_t> b);

void rdsf_score(std::span<const uint32_t> integral, const IntegralHistogramShape& shape,
                std::span<const rdsf::WindowCells> windows, std::span<const uint32_t> packed_weak,
                const rdsf::ScoreParams& params, std::span<rdsf::WindowScore> scores, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
