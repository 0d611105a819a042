#include "kernels_cpu/disparity_to_depth.h"

namespace vkp::cpu {

void disparity_to_depth(std::span<const uint16_t> disparity, const DisparityToDepthParams& p, std::span<float> depth) {
  const float scaled = static_cast<float>(p.fx_baseline) * static_cast<float>(kDisparityScale);
  for (size_t i = 0; i < p.shape.pixels(); ++i)
    depth[i] = disparity[i] == 0 ? 0.0f : scaled / static_cast<float>(disparity[i]);
}

}  // namespace vkp::cpu
