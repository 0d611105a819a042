#include "kernels_cpu/plan_view_density.h"

#include <algorithm>
#include <vector>

#include "engine/core/error.h"

namespace vkp::cpu {

void plan_view_density(std::span<const float> depth, const PlanViewParams& p, std::span<uint32_t> density,
                       ThreadPool* pool) {
  p.grid.validate();
  require(depth.size() >= p.image.pixels() && density.size() >= p.grid.cells(), "plan_view_density: buffer too small");
  const size_t cells = p.grid.cells();
  const size_t height = static_cast<size_t>(p.image.height);
  const size_t grain = rows_grain(p.image.width, 16384);
  const size_t chunks = pool != nullptr ? pool->chunks(height, grain) : 1;
  std::vector<std::vector<uint32_t>> partial(chunks);
  const auto body = [&](size_t chunk, size_t v0, size_t v1) {
    std::vector<uint32_t>& grid = partial[chunk];
    grid.assign(cells, 0u);
    for (size_t v = v0; v < v1; ++v) {
      const float* row = depth.data() + v * static_cast<size_t>(p.image.width);
      for (int u = 0; u < p.image.width; ++u) {
        uint32_t cell, weight;
        if (plan_view_cell(u, static_cast<int>(v), row[u], p, cell, weight)) grid[cell] += weight;
      }
    }
  };
  if (pool != nullptr)
    pool->parallel_chunks(height, grain, body);
  else
    body(0, 0, height);
  std::fill_n(density.begin(), cells, 0u);
  for (const auto& grid : partial)
    for (size_t i = 0; i < grid.size(); ++i) density[i] += grid[i];
}

}  // namespace vkp::cpu
