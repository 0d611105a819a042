#include "kernels_cpu/depth_quantize.h"

#include <algorithm>
#include <array>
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

namespace {

constexpr size_t kBlock = 256;

// One block of pixels with the reference's rule as arithmetic: the bin is the number of interior
// edges at or below z, counted edge by edge over the whole block, so every loop is straight
// vector code (compare, subtract the mask) and the result is the reference's by definition.
// Compiled for AVX2 and for the baseline; the comparisons are the same in both. z holds kBlock
// readable floats, of which the first n are pixels.
__attribute__((target_clones("avx2", "default"))) void quantize_block(const float* z, size_t n, const float* edges,
                                                                      int bins, uint8_t* out) {
  std::array<int32_t, kBlock> count{};
  for (int k = 1; k < bins; ++k) {
    const float e = edges[k];
    for (size_t j = 0; j < kBlock; ++j) count[j] += e <= z[j] ? 1 : 0;
  }
  const float lo = edges[0], hi = edges[bins];
  for (size_t j = 0; j < n; ++j) {
    const uint32_t u = std::bit_cast<uint32_t>(z[j]);
    const uint32_t exponent = (u >> 23) & 0xffu;
    const bool reading = (u >> 31) == 0 && exponent != 0 && exponent != 0xffu;
    const bool inside = reading && z[j] >= lo && z[j] < hi;
    out[j] = inside ? static_cast<uint8_t>(count[j]) : DepthBinning::kNoBin;
  }
}

}  // namespace

void depth_quantize(std::span<const float> depth, const DepthBinning& binning, std::span<uint8_t> bins, ThreadPool* pool) {
  require(bins.size() >= depth.size(), "depth_quantize: bins buffer smaller than the depth buffer");
  const std::vector<float> edges = binning.edges();
  const size_t blocks = (depth.size() + kBlock - 1) / kBlock;
  parallel_for(pool, blocks, 32, [&](size_t first, size_t end) {
    for (size_t b = first; b < end; ++b) {
      const size_t at = b * kBlock, n = std::min(kBlock, depth.size() - at);
      if (n == kBlock) {
        quantize_block(depth.data() + at, n, edges.data(), binning.bins, bins.data() + at);
        continue;
      }
      std::array<float, kBlock> tail;  // the last, partial block, padded with no reading
      tail.fill(0.0f);
      std::copy_n(depth.data() + at, n, tail.data());
      quantize_block(tail.data(), n, edges.data(), binning.bins, bins.data() + at);
    }
  });
  std::fill(bins.begin() + static_cast<std::ptrdiff_t>(depth.size()), bins.end(), DepthBinning::kNoBin);
}

}  // namespace vkp::cpu
