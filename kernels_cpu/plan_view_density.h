// Seed 004's weighted plan-view density image (eqs. 1-2; engine/kernels/plan_view_layout.h has the
// frame, the grid and the weight): each depth reading whose height above the floor lies in
// [min_height_m, max_height_m) adds floor(z^2 * area_scale + 0.5) to the grid cell below it.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/plan_view_layout.h"

namespace vkp::cpu {

// depth: p.image.pixels() floats (metres), row-major; density: p.grid.cells() uint32, written
// whole. Split over image rows, each chunk into a grid of its own, then added: integer sums, so
// the result does not depend on the split.
void plan_view_density(std::span<const float> depth, const PlanViewParams& p, std::span<uint32_t> density,
                       ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
