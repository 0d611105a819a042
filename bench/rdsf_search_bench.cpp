// The RDSF trainer's search kernels on both backends, at the training set's size: one codes
// chunk (the pairs whose codes fill one 128 MiB buffer at 28,760 samples) of rdsf_bin_weights,
// the per-round cost (a round is 120,786 / 4,666 = 25.9 such chunks), and rdsf_pair_bins over one
// q block of the 492 rectangles (a boost codes 120,786 pairs x 28,760 samples once).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "kernels_cpu/rdsf_bin_weights.h"
#include "kernels_cpu/rdsf_pair_bins.h"

namespace vkp::bench {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kSamples = 28760, kBins = 25, kRects = 492, kBlock = 4096;

// q of random sparse normalised histograms (a few occupied bins, as windows' histograms are).
std::vector<uint16_t> random_q(int rects, int block, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<uint16_t> q(size_t(rects) * kBins * block, 0);
  std::uniform_int_distribution<int> bin(0, kBins - 1), count(1, 300);
  std::vector<int> c(kBins);
  for (int r = 0; r < rects; ++r)
    for (int i = 0; i < block; ++i) {
      std::fill(c.begin(), c.end(), 0);
      for (int k = 0; k < 3; ++k) c[bin(rng)] += count(rng);
      const int total = c[0] + std::accumulate(c.begin() + 1, c.end(), 0);
      for (int n = 0; n < kBins; ++n)
        q[(size_t(r) * kBins + n) * block + i] =
            static_cast<uint16_t>(std::sqrt(double(c[n]) / total) * rdsf::kSqrtOne + 0.5);
    }
  return q;
}

std::vector<uint32_t> random_pairs(int pairs, int rects, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> r(0, rects - 1);
  std::vector<uint32_t> out(pairs);
  for (auto& p : out) p = static_cast<uint32_t>(r(rng)) | static_cast<uint32_t>(r(rng)) << 16;
  return out;
}

std::vector<uint8_t> labels(int n) {
  std::vector<uint8_t> l(n);
  for (int i = 0; i < n; ++i) l[i] = i % 3 == 0;
  return l;
}

void BM_RdsfPairBins(benchmark::State& state, const std::string& label, int pairs) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  Backend& be = *b->backend;
  const std::vector<uint16_t> q = random_q(kRects, kBlock, 1);
  const std::vector<uint32_t> ids = random_pairs(pairs, kRects, 2);
  const std::vector<uint8_t> lab = labels(kBlock);
  const rdsf::PairBinsParams p{kRects, kBins, kBlock, kBlock, pairs, kBlock, 0, 32};
  auto qb = be.create_buffer(q.size() * 2), pb = be.create_buffer(ids.size() * 4), lb = be.create_buffer(kBlock),
       cb = be.create_buffer(rdsf::pair_codes_bytes(pairs, kBlock));
  be.upload(*qb, q.data(), q.size() * 2);
  be.upload(*pb, ids.data(), ids.size() * 4);
  be.upload(*lb, lab.data(), lab.size());
  double device_ms = 0;
  auto run = [&] {
    Frame f = be.begin_frame();
    be.rdsf_pair_bins(*qb, *pb, *lb, *cb, p);
    for (const auto& k : f.submit()) device_ms += k.ms;
  };
  run();
  std::vector<uint8_t> got(rdsf::pair_codes_bytes(pairs, kBlock)), want(got.size());
  be.download(*cb, got.data(), got.size());
  cpu::rdsf_pair_bins(q, ids, lab, want, p);
  if (got != want) return fail(state, "codes differ from kernels_cpu's");
  device_ms = 0;
  for (auto _ : state) run();
  state.SetItemsProcessed(state.iterations() * int64_t{pairs} * kBlock);
  state.counters["device_ms"] = device_ms / static_cast<double>(state.iterations());
}

void BM_RdsfBinWeights(benchmark::State& state, const std::string& label, int pairs) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  Backend& be = *b->backend;
  // Codes of 32 rectangles' pairs over all samples, repeated to fill the chunk.
  const int rects = 32;
  const std::vector<uint16_t> q = random_q(rects, kSamples, 3);
  const std::vector<uint32_t> ids = random_pairs(pairs, rects, 4);
  const rdsf::PairBinsParams bp{rects, kBins, kSamples, kSamples, pairs, kSamples, 0, 32};
  std::vector<uint8_t> codes(rdsf::pair_codes_bytes(pairs, kSamples));
  cpu::ThreadPool pool(2);
  cpu::rdsf_pair_bins(q, ids, labels(kSamples), codes, bp, &pool);
  std::vector<uint32_t> w(kSamples);
  std::mt19937_64 rng(5);
  for (auto& v : w) v = static_cast<uint32_t>(rng() % ((uint64_t{1} << 32) / kSamples));  // Σ < 2^32
  const rdsf::BinWeightsParams p{pairs, kSamples, kSamples, 64};
  auto cb = be.create_buffer(codes.size()), wb = be.create_buffer(w.size() * 4),
       sb = be.create_buffer(size_t(pairs) * 64 * 4);
  be.upload(*cb, codes.data(), codes.size());
  be.upload(*wb, w.data(), w.size() * 4);
  double device_ms = 0;
  auto run = [&] {
    Frame f = be.begin_frame();
    be.rdsf_bin_weights(*cb, *wb, *sb, p);
    for (const auto& k : f.submit()) device_ms += k.ms;
  };
  run();
  std::vector<uint32_t> got(size_t(pairs) * 64), want(got.size());
  be.download(*sb, got.data(), got.size() * 4);
  cpu::rdsf_bin_weights(codes, w, want, p);
  if (got != want) return fail(state, "sums differ from kernels_cpu's");
  device_ms = 0;
  const auto t0 = Clock::now();
  for (auto _ : state) run();
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count() / state.iterations();
  state.SetItemsProcessed(state.iterations() * int64_t{pairs} * kSamples);
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(codes.size()));
  state.counters["device_ms"] = device_ms / static_cast<double>(state.iterations());
  state.counters["round_s"] = seconds * 120786.0 / pairs;  // all pairs at this rate
}

const bool kRegistered = [] {
  for (const char* label : {"cpu", "vulkan"}) {
    const std::string l = label;
    const Timing slow{3, 0, 1};
    for (int pairs : {512, 4666})
      add_benchmark("RdsfBinWeights/" + l + "/" + std::to_string(pairs) + "pairs_28760samples",
                    [=](benchmark::State& s) { BM_RdsfBinWeights(s, l, pairs); }, slow);
    for (int pairs : {512, 4666})
      add_benchmark("RdsfPairBins/" + l + "/" + std::to_string(pairs) + "pairs_4096samples",
                    [=](benchmark::State& s) { BM_RdsfPairBins(s, l, pairs); }, slow);
  }
  return true;
}();

}  // namespace
}  // namespace vkp::bench
