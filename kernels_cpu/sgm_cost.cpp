#include "kernels_cpu/sgm_cost.h"

#include <algorithm>
#include <bit>
#include <vector>

#include "engine/core/error.h"
#include "engine/kernels/census.h"

namespace vkp::cpu {

namespace {

// One row's codes as one 64-bit word per pixel, so a cost is one xor and one popcount.
void row_codes(std::span<const uint32_t> census, size_t row, int width, std::vector<uint64_t>& out) {
  out.resize(width);
  for (int x = 0; x < width; ++x)
    out[x] = static_cast<uint64_t>(census[2 * (row + x)]) | static_cast<uint64_t>(census[2 * (row + x) + 1]) << 32;
}

// Compiled twice, with the POPCNT instruction and without, picked at load time by the CPU's
// features (GCC target_clones): the same integers, several times faster where POPCNT exists.
__attribute__((target_clones("popcnt", "default"))) void row_costs(const uint64_t* left, const uint64_t* right,
                                                                    int width, int D, uint8_t* out) {
  for (int x = 0; x < width; ++x, out += D) {
    const int inside = std::min(D, x + 1);  // d <= x: right pixel x - d exists
    for (int d = 0; d < inside; ++d) out[d] = static_cast<uint8_t>(std::popcount(left[x] ^ right[x - d]));
    const auto clamped = static_cast<uint8_t>(std::popcount(left[x] ^ right[0]));
    for (int d = inside; d < D; ++d) out[d] = clamped;
  }
}

}  // namespace

void sgm_cost(std::span<const uint32_t> census_left, std::span<const uint32_t> census_right,
              const SgmCostParams& p, std::span<uint8_t> cost, ThreadPool* pool) {
  const size_t pixels = p.shape.pixels();
  const int W = p.shape.width, D = p.disparities;
  require(census_left.size() >= pixels * kCensusWords && census_right.size() >= pixels * kCensusWords,
          "sgm_cost: census codes smaller than the image");
  require(cost.size() >= sgm_cost_bytes(pixels, D), "sgm_cost: cost volume too small");
  parallel_for(pool, static_cast<size_t>(p.shape.height), rows_grain(W * D, 16384), [&](size_t y0, size_t y1) {
    std::vector<uint64_t> left, right;
    for (size_t y = y0; y < y1; ++y) {
      const size_t row = y * W;
      row_codes(census_left, row, W, left);
      row_codes(census_right, row, W, right);
      row_costs(left.data(), right.data(), W, D, cost.data() + row * D);
    }
  });
}

}  // namespace vkp::cpu
