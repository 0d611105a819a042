// The trainer's per-round weighted histograms: CPU and shader bit for bit against a plainly
// written reference, on random codes (every byte value, those past the slots counting nowhere),
// weights that wrap uint32 and weights of a real round, several sizes, and on codes of the real
// five_people frame.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "equivalence_harness.h"
#include "kernels_cpu/rdsf_pair_bins.h"
#include "rdsf_search_support.h"
#include "test_support.h"

namespace vkp {
namespace {

struct WeightsCase {
  int pairs, samples, slots;
  bool wrap;  // weights over the whole uint32 range (sums wrap) instead of a normalised round's
  uint64_t seed;
};

std::string case_name(const WeightsCase& c) {
  return std::to_string(c.pairs) + "pairs_" + std::to_string(c.samples) + "samples_" + std::to_string(c.slots) +
         "slots" + (c.wrap ? "_wrap" : "") + "_seed" + std::to_string(c.seed);
}

std::vector<uint32_t> reference(const std::vector<uint8_t>& codes, const std::vector<uint32_t>& w,
                                const rdsf::BinWeightsParams& p) {
  std::vector<uint32_t> sums(size_t(p.pairs) * p.slots, 0);
  for (int j = 0; j < p.pairs; ++j)
    for (int i = 0; i < p.samples; ++i) {
      const int c = codes[size_t(j) * p.row_bytes + i];
      if (c < p.slots) sums[size_t(j) * p.slots + c] += w[i];
    }
  return sums;
}

void expect_sums_match(Backend& vulkan, const std::vector<uint8_t>& codes, const std::vector<uint32_t>& w,
                       const rdsf::BinWeightsParams& p, const std::string& name) {
  test::KernelCase c;
  c.kernel = "rdsf_bin_weights " + name;
  c.input("codes", codes).input("weights", w);
  c.output("sums", size_t(p.pairs) * p.slots * 4, test::Element::kU32);
  c.record = [p](Backend& b, test::KernelBuffers& buf, int) {
    b.rdsf_bin_weights(buf.in("codes"), buf.in("weights"), buf.out("sums"), p);
  };
  const test::Equivalence e = test::expect_equivalent(vulkan, c);
  test::KernelRun want = test::reference_run(c, "reference");
  want.set(c, "sums", reference(codes, w, p));
  EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
}

class RdsfBinWeightsEquivalence : public testing::TestWithParam<WeightsCase> {};

TEST_P(RdsfBinWeightsEquivalence, BackendsMatchTheReference) {
  VKP_REQUIRE_VULKAN(vulkan);
  const WeightsCase& k = GetParam();
  std::mt19937_64 rng(k.seed);
  const rdsf::BinWeightsParams p{k.pairs, k.samples, (k.samples + 3) / 4 * 4 + 4, k.slots};
  std::vector<uint8_t> codes(size_t(p.pairs) * p.row_bytes);
  for (auto& c : codes) c = static_cast<uint8_t>(rng() % (k.slots + 8));  // some past the slots
  std::vector<double> dw(k.samples);
  for (auto& v : dw) v = std::exponential_distribution<double>(1.0)(rng);
  std::vector<uint32_t> w = rdsf::fixed_point_weights(dw);
  if (k.wrap)
    for (auto& v : w) v = static_cast<uint32_t>(rng());
  expect_sums_match(*vulkan, codes, w, p, case_name(k));
}

INSTANTIATE_TEST_SUITE_P(Cases, RdsfBinWeightsEquivalence,
                         testing::Values(WeightsCase{1, 1, 64, false, 1}, WeightsCase{3, 5, 1, false, 2},
                                         WeightsCase{13, 1000, 64, false, 3}, WeightsCase{7, 4099, 256, false, 4},
                                         WeightsCase{300, 257, 64, true, 5}, WeightsCase{64, 130, 7, true, 6}),
                         [](const testing::TestParamInfo<WeightsCase>& p) { return case_name(p.param); });

TEST(RdsfBinWeightsEquivalenceFivePeople, EveryPairMatchesOnTheRealFrame) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  const test::SearchTable t = test::five_people_table(pcd.string(), 150, 22);
  const int row = 152;
  std::vector<uint32_t> pairs;
  for (const auto& [a, b] : test::pairs_of(t.rectangles())) pairs.push_back(a | b << 16);
  std::vector<uint8_t> labels;
  for (int8_t y : t.labels) labels.push_back(y > 0 ? 1 : 0);
  const rdsf::PairBinsParams bp{t.rectangles(), t.bins, row, t.samples, static_cast<int>(pairs.size()), row, 0, 32};
  std::vector<uint8_t> codes(size_t(bp.pairs) * row);
  cpu::rdsf_pair_bins(test::kernel_q(t, 0, t.samples, row), pairs, labels, codes, bp);
  std::vector<double> dw(t.samples);
  std::mt19937_64 rng(4);
  for (auto& v : dw) v = std::exponential_distribution<double>(1.0)(rng);
  expect_sums_match(*vulkan, codes, rdsf::fixed_point_weights(dw), {bp.pairs, t.samples, row, 64}, "five_people");
}

}  // namespace
}  // namespace vkp
