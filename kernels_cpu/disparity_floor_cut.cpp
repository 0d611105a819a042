#include "kernels_cpu/disparity_floor_cut.h"

namespace vkp::cpu {

bool above_floor_cut(const DisparityFloorCutParams& p, int x, int y, uint16_t v) {
  const float g = (p.gx * static_cast<float>(x) + p.gy * static_cast<float>(y)) + p.g0;
  return p.fx_baseline_16 * g >= p.height_rhs * static_cast<float>(v);
}

void disparity_floor_cut(std::span<const uint16_t> disparity, const DisparityFloorCutParams& p,
                         std::span<uint16_t> out, ThreadPool* pool) {
  const size_t width = static_cast<size_t>(p.image.width);
  parallel_for(pool, static_cast<size_t>(p.image.height), 16, [&](size_t first, size_t end) {
    for (size_t y = first; y < end; ++y)
      for (size_t x = 0; x < width; ++x) {
        const size_t i = y * width + x;
        const uint16_t v = disparity[i];
        out[i] = v != 0 && above_floor_cut(p, static_cast<int>(x), static_cast<int>(y), v) ? v : 0;
      }
  });
}

}  // namespace vkp::cpu
