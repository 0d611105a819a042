// The trainer's exhaustive search: every pair's Z equals a brute-force double-precision search
// and the argmin is the true one (split into many chunks and blocks, on both backends); the CPU
// and Vulkan backends give identical sums on the real frame and boost the identical model; the
// CPU kernels' thread count changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kernels_cpu/rdsf_bin_weights.h"
#include "kernels_cpu/rdsf_pair_bins.h"
#include "rdsf_search_support.h"
#include "test_support.h"
#include "train/rdsf/pair_search.h"

namespace vkp::rdsf {
namespace {

// Z of every pair in double from the float table: S = Σ q_a q_b, bin ⌊S K⌋ clamped, W± sums.
std::vector<double> brute_force_z(const test::SearchTable& t, const std::vector<std::pair<int, int>>& pairs,
                                  const std::vector<double>& w, int k) {
  std::vector<double> z;
  std::vector<double> pos(k), neg(k);
  for (const auto& [a, b] : pairs) {
    std::fill(pos.begin(), pos.end(), 0.0);
    std::fill(neg.begin(), neg.end(), 0.0);
    for (int i = 0; i < t.samples; ++i) {
      double s = 0;
      for (int n = 0; n < t.bins; ++n)
        s += double{t.q[a][size_t(i) * t.bins + n]} * double{t.q[b][size_t(i) * t.bins + n]};
      const int bin = std::min(static_cast<int>(std::floor(s * k)), k - 1);
      (t.labels[i] > 0 ? pos : neg)[bin] += w[i];
    }
    double sum = 0;
    for (int j = 0; j < k; ++j) sum += std::sqrt(pos[j] * neg[j]);
    z.push_back(2 * sum);
  }
  return z;
}

// Weights that are multiples of 2^-31 summing to 1, as the search's fixed point holds them.
std::vector<double> grid_weights(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> raw(n);
  for (auto& v : raw) v = std::exponential_distribution<double>(1.0)(rng);
  const std::vector<uint32_t> u = fixed_point_weights(raw);
  int64_t total = 0;
  for (uint32_t v : u) total += v;
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) w[i] = u[i] / kWeightOne;
  w[0] += static_cast<double>((int64_t{1} << 31) - total) / kWeightOne;  // the rounding's excess, so Σ = 1
  return w;
}

void expect_brute_force(Backend& backend) {
  const test::SearchTable t = test::random_search_table(40, 25, 301, 7);
  const auto pairs = test::pairs_of(t.rectangles());
  const std::vector<double> w = grid_weights(t.samples, 8);
  // 100 pairs per chunk and 12 samples per q block: the winner is found across 8 chunks x 26 blocks.
  PairSearch search(backend, t.view(), t.labels, pairs, 32, 304 * 100);
  const std::vector<uint32_t> sums = search.bin_sums(fixed_point_weights(w));
  const std::vector<double> want = brute_force_z(t, pairs, w, 32);
  ASSERT_EQ(sums.size(), pairs.size() * 64);
  for (size_t f = 0; f < pairs.size(); ++f)
    ASSERT_EQ(fixed_point_z(std::span<const uint32_t>(sums).subspan(f * 64, 64)), want[f]) << "pair " << f;
  const auto best = std::min_element(want.begin(), want.end());  // the first of equal minima
  const FeatureSearch::Found found = search.best(w);
  EXPECT_EQ(found.feature, best - want.begin());
  EXPECT_EQ(found.z, *best);
  EXPECT_LT(*best, want[0]);  // the minimum is not the first pair, so the search had to look
}

TEST(RdsfPairSearch, EveryPairsZIsTheBruteForceDoubleSearchsOnCpu) { expect_brute_force(test::cpu_backend()); }

TEST(RdsfPairSearch, EveryPairsZIsTheBruteForceDoubleSearchsOnVulkan) {
  VKP_REQUIRE_VULKAN(vulkan);
  expect_brute_force(*vulkan);
}

TEST(RdsfPairSearch, FixedPointWeightsKeepTheTotalWithinUint32) {
  const std::vector<double> w(1001, 1.0);
  const std::vector<uint32_t> u = fixed_point_weights(w);
  uint64_t total = 0;
  for (uint32_t v : u) total += v;
  EXPECT_NEAR(static_cast<double>(total), kWeightOne, 1001);
  EXPECT_LT(total, uint64_t{1} << 32);
  EXPECT_EQ(u[0], static_cast<uint32_t>(std::llround(kWeightOne / 1001)));
}

// The real frame's table, all 120,786 pairs: the two backends' sums are the same integers.
TEST(RdsfPairSearch, CpuAndVulkanSumsAreIdenticalOnTheRealFrame) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  const test::SearchTable t = test::five_people_table(pcd.string(), 120, 31);
  const auto pairs = all_rectangle_pairs();
  const std::vector<uint32_t> w = fixed_point_weights(grid_weights(t.samples, 2));
  PairSearch cpu(test::cpu_backend(), t.view(), t.labels, pairs, 32);
  PairSearch gpu(*vulkan, t.view(), t.labels, pairs, 32);
  EXPECT_EQ(cpu.bin_sums(w), gpu.bin_sums(w));
}

// The float values Real AdaBoost reads for the table and weight update, from the same table.
class TableSource final : public FeatureSource {
 public:
  TableSource(const test::SearchTable& t, std::vector<std::pair<int, int>> pairs) : t_(t), pairs_(std::move(pairs)) {}
  int samples() const override { return t_.samples; }
  int features() const override { return static_cast<int>(pairs_.size()); }
  void values(int f, std::span<float> out) const override {
    const auto [a, b] = pairs_[f];
    for (int i = 0; i < t_.samples; ++i) {
      float s = 0;
      for (int n = 0; n < t_.bins; ++n) s += t_.q[a][size_t(i) * t_.bins + n] * t_.q[b][size_t(i) * t_.bins + n];
      out[i] = std::min(s, 1.0f);
    }
  }

 private:
  const test::SearchTable& t_;
  std::vector<std::pair<int, int>> pairs_;
};

TEST(RdsfPairSearch, CpuAndVulkanBoostTheIdenticalModel) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  test::SearchTable t = test::five_people_table(pcd.string(), 240, 41);
  // Labels by a feature of the frame (window depth shows in rectangle 0's histogram), so the
  // rounds have something to find.
  for (int i = 0; i < t.samples; ++i) t.labels[i] = t.q[0][size_t(i) * t.bins + 10] > 0.3f ? 1 : -1;
  t.labels[0] = 1;
  t.labels[1] = -1;
  const auto pairs = all_rectangle_pairs();
  const TableSource src(t, pairs);
  BoostOptions o;
  o.rounds = 6;
  PairSearch cpu_search(test::cpu_backend(), t.view(), t.labels, pairs, o.lut_bins);
  PairSearch gpu_search(*vulkan, t.view(), t.labels, pairs, o.lut_bins);
  const BoostResult a = real_adaboost(src, cpu_search, t.labels, o);
  const BoostResult b = real_adaboost(src, gpu_search, t.labels, o);
  ASSERT_EQ(a.weak.size(), b.weak.size());
  for (size_t r = 0; r < a.weak.size(); ++r) {
    EXPECT_EQ(a.weak[r].feature, b.weak[r].feature) << "round " << r;
    EXPECT_EQ(a.weak[r].lut, b.weak[r].lut) << "round " << r;
    EXPECT_EQ(a.weak[r].z, b.weak[r].z) << "round " << r;
  }
  EXPECT_EQ(a.training_error, b.training_error);
}

TEST(RdsfPairSearch, ThreadCountDoesNotChangeCodesOrSums) {
  const test::SearchTable t = test::random_search_table(30, 25, 203, 9);
  std::vector<uint32_t> pairs;
  for (const auto& [a, b] : test::pairs_of(t.rectangles())) pairs.push_back(a | b << 16);
  std::vector<uint8_t> labels;
  for (int8_t y : t.labels) labels.push_back(y > 0 ? 1 : 0);
  const PairBinsParams bp{t.rectangles(), t.bins, 204, t.samples, static_cast<int>(pairs.size()), 204, 0, 32};
  const std::vector<uint16_t> q = test::kernel_q(t, 0, t.samples, 204);
  const std::vector<uint32_t> w = fixed_point_weights(grid_weights(t.samples, 3));
  std::vector<uint8_t> codes1(pairs.size() * 204), codes3(codes1.size());
  cpu::ThreadPool one(1), two(2), three(3);
  cpu::rdsf_pair_bins(q, pairs, labels, codes1, bp, &one);
  cpu::rdsf_pair_bins(q, pairs, labels, codes3, bp, &three);
  EXPECT_EQ(codes1, codes3);
  const BinWeightsParams wp{bp.pairs, t.samples, 204, 64};
  std::vector<uint32_t> sums1(pairs.size() * 64), sums2(sums1.size());
  cpu::rdsf_bin_weights(codes1, w, sums1, wp, &one);
  cpu::rdsf_bin_weights(codes1, w, sums2, wp, &two);
  EXPECT_EQ(sums1, sums2);
}

}  // namespace
}  // namespace vkp::rdsf
