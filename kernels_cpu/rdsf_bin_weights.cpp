#include "kernels_cpu/rdsf_bin_weights.h"

#include <algorithm>
#include <array>
#include <memory>
#include <vector>

#include "kernels_cpu/thread_pool.h"

namespace vkp::cpu {

namespace {

constexpr int kLanes = 4;  // partial histograms, so consecutive samples do not wait on one counter

// Every byte value has a counter, so no code needs a bounds test; those >= slots are never read.
using Partial = std::array<std::array<uint32_t, 256>, kLanes>;

void pair_histogram(const uint8_t* c, const uint32_t* w, int samples, int slots, Partial& h, uint32_t* out) {
  for (auto& lane : h) std::fill(lane.begin(), lane.begin() + slots, 0u);
  int i = 0;
  for (; i + kLanes <= samples; i += kLanes)
    for (int l = 0; l < kLanes; ++l) h[l][c[i + l]] += w[i + l];
  for (; i < samples; ++i) h[0][c[i]] += w[i];
  for (int s = 0; s < slots; ++s) out[s] = h[0][s] + h[1][s] + h[2][s] + h[3][s];
}

}  // namespace

void rdsf_bin_weights(std::span<const uint8_t> codes, std::span<const uint32_t> weights, std::span<uint32_t> sums,
                      const rdsf::BinWeightsParams& p, ThreadPool* pool) {
  parallel_for(pool, static_cast<size_t>(p.pairs), 16, [&](size_t begin, size_t end) {
    auto h = std::make_unique<Partial>();
    for (auto& lane : *h) lane.fill(0u);
    for (size_t j = begin; j < end; ++j)
      pair_histogram(codes.data() + static_cast<size_t>(j) * p.row_bytes, weights.data(), p.samples, p.slots, *h,
                     sums.data() + static_cast<size_t>(j) * p.slots);
  });
}

}  // namespace vkp::cpu
