#include "kernels_cpu/disparity_to_depth.h"

namespace vkp::cpu {

void disparity_to_depth(std::span<const uint16_t> disparity, const DisparityToDepthParams& p, std::span<float> depth, ThreadPool* pool) {
  const float scaled = static_cast<float>(p.fx_baseline) * static_cast<float>(kDisparityScale);
  parallel_for(pool, p.shape.pixels(), 8192, [&](size_t first, size_t end) {
    for (size_t i = first; i < end; ++i) depth[i] = disparity[i] == 0 ? 0.0f : scaled / static_cast<float>(disparity[i]);
  });
}

}  // namespace vkp::cpu
