// disparity_to_depth: the CPU reference at known points, and the shader against it within the
// float divide's precision on every disparity value class.
//
// Tolerance, shader vs CPU: 3 ulp of the CPU's value (Vulkan promises 2.5 ulp for a float
// divide; the multiply by 16 on the host is exact), and 0 exactly where there is no match.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "equivalence_harness.h"
#include "kernels_cpu/disparity_to_depth.h"
#include "test_support.h"

namespace vkp {
namespace {

// A rig of fx = 700 px and a 0.12 m baseline.
constexpr double kFxBaseline = 700.0 * 0.12;

TEST(DisparityToDepth, FollowsTheRig) {
  const ImageShape s{3, 1};
  const std::vector<uint16_t> disp = {0, 509, 0};
  std::vector<float> depth(3);
  cpu::disparity_to_depth(disp, {s, kFxBaseline}, depth);
  EXPECT_EQ(depth[0], 0.0f);
  EXPECT_NEAR(depth[1], 84.0 * 16 / 509, 1e-4);
}

struct DepthCase {
  std::string name;
  ImageShape shape;
  double fx_baseline;
  uint64_t seed;  // 0: every disparity from 0 up in steps of 509/16 px
};

void PrintTo(const DepthCase& c, std::ostream* os) { *os << c.name; }

std::vector<uint16_t> disparities(const DepthCase& c) {
  std::vector<uint16_t> d(disparity_bytes(c.shape.pixels()) / 2, 0);
  std::mt19937_64 rng(c.seed);
  for (size_t i = 0; i < c.shape.pixels(); ++i) {
    if (c.seed == 0) d[i] = static_cast<uint16_t>(i * 509 % 65536);
    else d[i] = rng() % 4 == 0 ? 0 : static_cast<uint16_t>(rng() % 3 == 0 ? 1 + rng() % 4 : rng());  // holes, tiny, any
  }
  return d;
}

class DisparityToDepthEquivalence : public testing::TestWithParam<DepthCase> {};

TEST_P(DisparityToDepthEquivalence, ShaderAgreesWithCpuWithinThreeUlp) {
  VKP_REQUIRE_VULKAN(vk);
  const DepthCase& p = GetParam();
  const auto disp = disparities(p);
  const DisparityToDepthParams params{p.shape, p.fx_baseline};
  test::KernelCase c;
  c.kernel = "disparity_to_depth";
  c.input("disparity", disp).output("depth", p.shape.pixels() * sizeof(float), test::Element::kF32, test::Tolerance::ulp(3));
  c.record = [params](Backend& b, test::KernelBuffers& buf, int) {
    b.disparity_to_depth(buf.in("disparity"), buf.out("depth"), params);
  };
  const test::Equivalence e = test::expect_equivalent(*vk, c);
  std::vector<float> want(p.shape.pixels());
  cpu::disparity_to_depth(disp, params, want);
  EXPECT_EQ(e.cpu.get<float>(c, "depth"), want) << "the CPU backend is the reference itself";
}

INSTANTIATE_TEST_SUITE_P(Cases, DisparityToDepthEquivalence,
                         testing::Values(DepthCase{"1x1_seed1", {1, 1}, kFxBaseline, 1},
                                         DepthCase{"129x3_sweep", {129, 3}, kFxBaseline, 0},
                                         DepthCase{"67x31_seed2", {67, 31}, kFxBaseline, 2},
                                         DepthCase{"640x480_seed3_wide_rig", {640, 480}, 1400.0 * 0.5, 3}),
                         [](const testing::TestParamInfo<DepthCase>& p) { return p.param.name; });

}  // namespace
}  // namespace vkp
