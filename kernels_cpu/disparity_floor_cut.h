// Floor removal before seed 002's Y-D plane: disparities whose 3D point lies less than a given
// height above the floor plane are dropped, so that the floor does not pile up under every mound
// (engine/kernels/segment_kernels.h has the test, written without a divide).
#pragma once
#include <cstdint>
#include <span>

#include "engine/kernels/segment_kernels.h"
#include "kernels_cpu/thread_pool.h"

namespace vkp::cpu {

// out[p] = disparity[p] when it is 0 or its point is at least the params' height above the
// floor, else 0. Float operations in the order the header gives (the shader's order).
void disparity_floor_cut(std::span<const uint16_t> disparity, const DisparityFloorCutParams& params,
                         std::span<uint16_t> out, ThreadPool* pool = nullptr);

// The test for one pixel, for tests and the host reference.
bool above_floor_cut(const DisparityFloorCutParams& params, int x, int y, uint16_t v);

}  // namespace vkp::cpu
