#include "kernels_cpu/rdsf_pair_bins.h"

#include <algorithm>
#include <array>
#include <bit>

#include "kernels_cpu/thread_pool.h"

namespace vkp::cpu {

namespace {

// Samples per pass: the strip's sums stay in L1 while the 25 bins' rows stream past them.
constexpr int kStrip = 1024;

// S of one pair for `count` samples from qa, qb on, into s.
void pair_sums(const uint16_t* qa, const uint16_t* qb, int bins, size_t stride, int count, uint32_t* s) {
  std::fill(s, s + count, 0u);
  for (int n = 0; n < bins; ++n) {
    const uint16_t* x = qa + n * stride;
    const uint16_t* y = qb + n * stride;
    for (int i = 0; i < count; ++i) s[i] += static_cast<uint32_t>(x[i]) * static_cast<uint32_t>(y[i]);
  }
}

// Codes of one pair: a shift when the divisor is a power of two (K = 32 is), so the loop vectorises.
void pair_codes(const uint32_t* s, const uint8_t* labels, int count, uint32_t divisor, uint32_t k, uint8_t* out) {
  const uint32_t last = k - 1;
  if (std::has_single_bit(divisor)) {
    const int shift = std::countr_zero(divisor);
    for (int i = 0; i < count; ++i)
      out[i] = static_cast<uint8_t>(std::min(s[i] >> shift, last) + (labels[i] != 0 ? k : 0u));
  } else {
    for (int i = 0; i < count; ++i)
      out[i] = static_cast<uint8_t>(std::min(s[i] / divisor, last) + (labels[i] != 0 ? k : 0u));
  }
}

}  // namespace

void rdsf_pair_bins(std::span<const uint16_t> q, std::span<const uint32_t> pairs, std::span<const uint8_t> labels,
                    std::span<uint8_t> codes, const rdsf::PairBinsParams& p, ThreadPool* pool) {
  const size_t stride = static_cast<size_t>(p.block_samples);
  const size_t rect_words = static_cast<size_t>(p.bins) * stride;
  const int padded = rdsf::padded_samples(p.samples);
  const uint32_t divisor = rdsf::pair_bin_divisor(p.lut_bins);
  const auto last = static_cast<uint32_t>(p.rectangles - 1);
  parallel_for(pool, static_cast<size_t>(p.pairs), 16, [&](size_t begin, size_t end) {
    std::array<uint32_t, kStrip> s;
    for (size_t j = begin; j < end; ++j) {
      const uint32_t a = std::min(pairs[j] & 0xffffu, last), b = std::min(pairs[j] >> 16, last);
      uint8_t* out = codes.data() + static_cast<size_t>(j) * p.row_bytes + p.first_sample;
      for (int i0 = 0; i0 < p.samples; i0 += kStrip) {
        const int count = std::min(kStrip, p.samples - i0);
        pair_sums(q.data() + a * rect_words + i0, q.data() + b * rect_words + i0, p.bins, stride, count, s.data());
        pair_codes(s.data(), labels.data() + i0, count, divisor, static_cast<uint32_t>(p.lut_bins), out + i0);
      }
      std::fill(out + p.samples, out + padded, uint8_t{0});
    }
  });
}

}  // namespace vkp::cpu
