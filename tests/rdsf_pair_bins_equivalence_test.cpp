// The trainer's per-boost codes: CPU and shader bit for bit against a plainly written reference,
// on generated q tables (normalised, and raw 16-bit values whose S wraps), pair ids past the
// table (clamped), several block offsets and look-up-table sizes, and on the real five_people frame.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "equivalence_harness.h"
#include "rdsf_search_support.h"
#include "test_support.h"

namespace vkp {
namespace {

struct BinsCase {
  int rectangles, samples, block_samples, first_sample, pairs, lut_bins;
  bool raw;  // q uniform over 0..65535 instead of normalised histograms
  uint64_t seed;
};

std::string case_name(const BinsCase& c) {
  return std::to_string(c.rectangles) + "rects_" + std::to_string(c.samples) + "of" + std::to_string(c.block_samples) +
         "_at" + std::to_string(c.first_sample) + "_" + std::to_string(c.pairs) + "pairs_K" +
         std::to_string(c.lut_bins) + (c.raw ? "_raw" : "") + "_seed" + std::to_string(c.seed);
}

struct BinsInput {
  rdsf::PairBinsParams p;
  std::vector<uint16_t> q;
  std::vector<uint32_t> pairs;
  std::vector<uint8_t> labels, initial;
};

// Written from the header's rule, per byte, with 64-bit sums reduced modulo 2^32.
std::vector<uint8_t> reference(const BinsInput& in) {
  const rdsf::PairBinsParams& p = in.p;
  std::vector<uint8_t> out = in.initial;
  const uint32_t divisor = rdsf::pair_bin_divisor(p.lut_bins);
  for (int j = 0; j < p.pairs; ++j) {
    const uint32_t a = std::min<uint32_t>(in.pairs[j] & 0xffff, p.rectangles - 1);
    const uint32_t b = std::min<uint32_t>(in.pairs[j] >> 16, p.rectangles - 1);
    for (int i = 0; i < (p.samples + 3) / 4 * 4; ++i) {
      uint8_t code = 0;
      if (i < p.samples) {
        uint64_t s = 0;
        for (int n = 0; n < p.bins; ++n)
          s += uint64_t{in.q[(a * p.bins + n) * size_t(p.block_samples) + i]} *
               in.q[(b * p.bins + n) * size_t(p.block_samples) + i];
        const uint32_t bin = std::min<uint32_t>(static_cast<uint32_t>(s) / divisor, p.lut_bins - 1);
        code = static_cast<uint8_t>(bin + (in.labels[i] ? p.lut_bins : 0));
      }
      out[size_t(j) * p.row_bytes + p.first_sample + i] = code;
    }
  }
  return out;
}

void expect_codes_match(Backend& vulkan, const BinsInput& in, const std::string& name) {
  test::KernelCase c;
  c.kernel = "rdsf_pair_bins " + name;
  const rdsf::PairBinsParams p = in.p;
  c.input("q", in.q).input("pairs", in.pairs).input("labels", in.labels, (p.samples + 3) / 4 * 4);
  c.in_place("codes", in.initial, test::Element::kU8);
  c.record = [p](Backend& b, test::KernelBuffers& buf, int) {
    b.rdsf_pair_bins(buf.in("q"), buf.in("pairs"), buf.in("labels"), buf.out("codes"), p);
  };
  const test::Equivalence e = test::expect_equivalent(vulkan, c);
  test::KernelRun want = test::reference_run(c, "reference");
  want.set(c, "codes", reference(in));
  EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
}

class RdsfPairBinsEquivalence : public testing::TestWithParam<BinsCase> {};

TEST_P(RdsfPairBinsEquivalence, BackendsMatchTheReference) {
  VKP_REQUIRE_VULKAN(vulkan);
  const BinsCase& k = GetParam();
  std::mt19937_64 rng(k.seed);
  BinsInput in;
  const int bins = 25;
  in.p = {k.rectangles, bins, k.block_samples, k.samples, k.pairs, 0, k.first_sample, k.lut_bins};
  in.p.row_bytes = k.first_sample + (k.samples + 3) / 4 * 4 + 8;
  if (k.raw) {
    in.q.resize(size_t(k.rectangles) * bins * k.block_samples);
    for (auto& v : in.q) v = static_cast<uint16_t>(rng());
  } else {
    const test::SearchTable t = test::random_search_table(k.rectangles, bins, k.samples, k.seed);
    in.q = test::kernel_q(t, 0, k.samples, k.block_samples);
  }
  // Unit histograms give S = 2^30 exactly, the top of the range (the last bin).
  in.q[size_t(0) * k.block_samples] = static_cast<uint16_t>(rdsf::kSqrtOne);
  in.q[size_t(1) * bins * k.block_samples] = static_cast<uint16_t>(rdsf::kSqrtOne);
  std::uniform_int_distribution<uint32_t> id(0, k.rectangles + 2);  // some past the table: clamped
  in.pairs = {0u | 1u << 16};
  while (static_cast<int>(in.pairs.size()) < k.pairs) in.pairs.push_back(id(rng) | id(rng) << 16);
  in.labels.resize(k.samples);
  for (auto& l : in.labels) l = static_cast<uint8_t>(rng() % 3);  // 2 is positive too
  in.initial.resize(size_t(k.pairs) * in.p.row_bytes);
  for (auto& b : in.initial) b = static_cast<uint8_t>(rng());  // bytes outside the block must survive
  expect_codes_match(*vulkan, in, case_name(k));
}

INSTANTIATE_TEST_SUITE_P(Cases, RdsfPairBinsEquivalence,
                         testing::Values(BinsCase{2, 1, 4, 0, 1, 32, false, 1}, BinsCase{7, 5, 8, 4, 9, 32, false, 2},
                                         BinsCase{40, 301, 304, 0, 200, 32, false, 3},
                                         BinsCase{40, 299, 300, 8, 150, 7, false, 4},
                                         BinsCase{13, 97, 100, 0, 60, 128, false, 5},
                                         BinsCase{9, 130, 132, 4, 36, 32, true, 6}),
                         [](const testing::TestParamInfo<BinsCase>& p) { return case_name(p.param); });

TEST(RdsfPairBinsEquivalenceFivePeople, EveryPairMatchesOnTheRealFrame) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  const test::SearchTable t = test::five_people_table(pcd.string(), 150, 21);
  BinsInput in;
  const int block = 152;
  in.p = {t.rectangles(), t.bins, block, t.samples, 0, block, 0, 32};
  in.q = test::kernel_q(t, 0, t.samples, block);
  for (const auto& [a, b] : test::pairs_of(t.rectangles())) in.pairs.push_back(a | b << 16);
  in.p.pairs = static_cast<int>(in.pairs.size());
  for (int8_t y : t.labels) in.labels.push_back(y > 0 ? 1 : 0);
  in.initial.assign(size_t(in.p.pairs) * block, 0);
  expect_codes_match(*vulkan, in, "five_people");
}

}  // namespace
}  // namespace vkp
