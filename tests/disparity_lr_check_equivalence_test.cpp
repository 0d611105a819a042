// disparity_lr_check: the rule on a hand-made row, and the shader against the CPU bit for bit on
// random maps (holes, matches that come back and ones that do not, pointers past the left edge).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "equivalence_harness.h"
#include "kernels_cpu/disparity_lr_check.h"
#include "test_support.h"

namespace vkp {
namespace {

std::vector<uint16_t> random_map(const ImageShape& s, int max16, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<uint16_t> m(disparity_bytes(s.pixels()) / 2, 0);
  for (size_t i = 0; i < s.pixels(); ++i) m[i] = rng() % 5 == 0 ? 0 : static_cast<uint16_t>(rng() % (max16 + 1));
  return m;
}

TEST(DisparityLrCheck, KeepsOnlyMatchesThatComeBack) {
  const ImageShape s{8, 1};
  //                      x: 0   1   2   3    4   5   6    7
  std::vector<uint16_t> left = {16, 40, 0, 32, 40, 41, 120, 47};
  std::vector<uint16_t> right = {30, 0, 24, 40, 58, 40, 0, 0};
  std::vector<uint16_t> out(8, 9);
  cpu::disparity_lr_check(left, right, s, 16, out);
  // x0: xr = -1 -> 0. x1: v = 40 -> xr = 1 - 3 = -2 -> 0. x2: no match. x3: xr = 1, r = 0 -> 0.
  // x4: xr = 4 - 3 = 1 -> r = 0 -> 0. x5: (41 + 8) / 16 = 3, xr = 2, r = 24, |41 - 24| = 17 > 16 -> 0.
  // x6: xr = 6 - 8 < 0 -> 0. x7: (47 + 8) / 16 = 3, xr = 4, r = 58, |47 - 58| = 11 -> kept.
  EXPECT_EQ(out, (std::vector<uint16_t>{0, 0, 0, 0, 0, 0, 0, 47}));
}

struct LrCase {
  ImageShape shape;
  int max_diff16;
};

std::string case_name(const LrCase& c) {
  return std::to_string(c.shape.width) + "x" + std::to_string(c.shape.height) + "_maxdiff" +
         std::to_string(c.max_diff16);
}

void PrintTo(const LrCase& c, std::ostream* os) { *os << case_name(c); }

class DisparityLrCheckEquivalence : public testing::TestWithParam<LrCase> {};

TEST_P(DisparityLrCheckEquivalence, RandomMapsBitForBit) {
  VKP_REQUIRE_VULKAN(vk);
  const auto [s, max_diff16] = GetParam();
  const auto left = random_map(s, 40 * 16, 1), right = random_map(s, 40 * 16, 2);
  test::KernelCase c;
  c.kernel = "disparity_lr_check";
  c.input("left", left).input("right", right).output("out", disparity_bytes(s.pixels()), test::Element::kU16);
  c.record = [s, max_diff16](Backend& b, test::KernelBuffers& buf, int) {
    b.disparity_lr_check(buf.in("left"), buf.in("right"), buf.out("out"), s, max_diff16);
  };
  const test::Equivalence e = test::expect_equivalent(*vk, c);
  std::vector<uint16_t> want(left.size(), 0);
  cpu::disparity_lr_check(left, right, s, max_diff16, want);
  test::KernelRun reference = test::reference_run(c, "cpu::disparity_lr_check");
  reference.set(c, "out", want);
  EXPECT_TRUE(test::outputs_match(c, reference, e.cpu));
}

INSTANTIATE_TEST_SUITE_P(Sizes, DisparityLrCheckEquivalence,
                         testing::Values(LrCase{{1, 1}, 24}, LrCase{{3, 3}, 24}, LrCase{{101, 37}, 24},
                                         LrCase{{101, 37}, 0}, LrCase{{640, 480}, kDefaultLrMaxDiff16}),
                         [](const testing::TestParamInfo<LrCase>& p) { return case_name(p.param); });

}  // namespace
}  // namespace vkp
