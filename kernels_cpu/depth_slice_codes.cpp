#include "kernels_cpu/depth_slice_codes.h"

#include <algorithm>

#include "engine/core/error.h"

namespace vkp::cpu {

void depth_slice_codes(std::span<const float> depth, const DepthSliceParams& p, std::span<uint8_t> codes,
                       ThreadPool* pool) {
  p.validate();
  const size_t pixels = p.image.pixels();
  require(depth.size() >= pixels && codes.size() >= gray_bytes(pixels), "depth_slice_codes: buffer too small");
  const float near_mm = p.near_m * 1000.0f;
  const float far_mm = p.far_m * 1000.0f;
  const float scale = p.codes_per_mm();
  const auto body = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) codes[i] = depth_slice_code(depth[i], near_mm, far_mm, scale);
  };
  if (pool != nullptr)
    pool->parallel_for(pixels, 16384, body);
  else
    body(0, pixels);
  std::fill(codes.begin() + static_cast<std::ptrdiff_t>(pixels), codes.begin() + static_cast<std::ptrdiff_t>(gray_bytes(pixels)), uint8_t{0});
}

}  // namespace vkp::cpu
