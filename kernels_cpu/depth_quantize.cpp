#include "kernels_cpu/depth_quantize.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include "engine/core/error.h"

namespace vkp::cpu {

namespace {
// A reading is a positive, normal, finite float, tested on the bits as the shader must
// (Vulkan promises no IEEE NaN/denormal behaviour in float comparisons).
bool is_reading(float z) {
  const uint32_t u = std::bit_cast<uint32_t>(z);
  const uint32_t e = (u >> 23) & 0xffu;
  return (u >> 31) == 0 && e != 0 && e != 0xffu;
}

bool in_range(float z, std::span<const float> edges) {
  return is_reading(z) && z >= edges.front() && z < edges.back();
}
}  // namespace

uint8_t depth_bin_reference(float z, std::span<const float> edges) {
  if (!in_range(z, edges)) return DepthBinning::kNoBin;
  int bin = 0;
  for (size_t i = 1; i + 1 < edges.size(); ++i)
    if (edges[i] <= z) bin = static_cast<int>(i);
  return static_cast<uint8_t>(bin);
}

uint8_t depth_bin(float z, std::span<const float> edges, float inv_bin_m) {
  if (!in_range(z, edges)) return DepthBinning::kNoBin;
  const int last = static_cast<int>(edges.size()) - 2;
  int b = std::clamp(static_cast<int>((z - edges[0]) * inv_bin_m), 0, last);
  while (b > 0 && z < edges[b]) --b;
  while (b < last && z >= edges[b + 1]) ++b;
  return static_cast<uint8_t>(b);
}

void depth_quantize(std::span<const float> depth, const DepthBinning& binning, std::span<uint8_t> bins, ThreadPool* pool) {
  require(bins.size() >= depth.size(), "depth_quantize: bins buffer smaller than the depth buffer");
  const std::vector<float> edges = binning.edges();
  const float inv = 1.0f / binning.bin_m;
  parallel_for(pool, depth.size(), 8192, [&](size_t first, size_t end) {
    for (size_t i = first; i < end; ++i) bins[i] = depth_bin(depth[i], edges, inv);
  });
  std::fill(bins.begin() + static_cast<std::ptrdiff_t>(depth.size()), bins.end(), DepthBinning::kNoBin);
}

}  // namespace vkp::cpu
