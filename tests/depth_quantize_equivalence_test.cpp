// depth_quantize: both backends against the plain rule (kernels_cpu's depth_bin_reference), bit
// for bit, on random depths that hit every branch (holes, infinities, denormals, exact edges and
// the float just below them) and on the real five_people frame.
#include <gtest/gtest.h>

#include <string>

#include <vkpeople/io.hpp>
#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "test_support.h"

namespace vkp {
namespace {

struct QuantizeCase {
  int width, height;
  uint64_t seed;
  DepthBinning binning;
};

std::string case_name(const QuantizeCase& c) {
  return std::to_string(c.width) + "x" + std::to_string(c.height) + "_seed" + std::to_string(c.seed) + "_" +
         std::to_string(c.binning.bins) + "bins";
}

void PrintTo(const QuantizeCase& c, std::ostream* os) { *os << case_name(c); }

test::KernelCase quantize_case(const DepthFrame& f, const DepthBinning& binning) {
  const int pixels = static_cast<int>(f.depth_m.size());
  test::KernelCase c;
  c.kernel = "depth_quantize";
  c.input("depth", f.depth_m).output("bins", depth_bins_bytes(f.depth_m.size()), test::Element::kU8);
  c.record = [pixels, binning](Backend& b, test::KernelBuffers& buf, int) {
    b.depth_quantize(buf.in("depth"), buf.out("bins"), {pixels, binning});
  };
  return c;
}

void expect_reference(const DepthFrame& f, const DepthBinning& binning, Backend& vulkan) {
  const test::KernelCase c = quantize_case(f, binning);
  const test::Equivalence e = test::expect_equivalent(vulkan, c);
  test::KernelRun want = test::reference_run(c);
  want.set(c, "bins", test::reference_depth_bins(f, binning));
  EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
}

class DepthQuantizeEquivalence : public testing::TestWithParam<QuantizeCase> {};

TEST_P(DepthQuantizeEquivalence, RandomDepthsMatchTheRule) {
  VKP_REQUIRE_VULKAN(vulkan);
  const QuantizeCase& p = GetParam();
  expect_reference(test::random_depth_frame(p.width, p.height, p.seed, p.binning), p.binning, *vulkan);
}

// Pixel counts that are not whole words (1, 35, 561) check the kNoBin padding.
INSTANTIATE_TEST_SUITE_P(
    Sizes, DepthQuantizeEquivalence,
    testing::Values(QuantizeCase{1, 1, 1, {}}, QuantizeCase{7, 5, 3, {}}, QuantizeCase{640, 480, 2, {}},
                    QuantizeCase{33, 17, 7, DepthBinning{1, 0.0f, 8.0f}},
                    QuantizeCase{33, 17, 7, DepthBinning{16, 0.5f, 0.25f}},
                    QuantizeCase{320, 240, 7, DepthBinning{DepthBinning::kMaxBins, 0.0f, 0.1f}}),
    [](const testing::TestParamInfo<QuantizeCase>& p) { return case_name(p.param); });

TEST(DepthQuantizeEquivalenceReal, FivePeopleMatchesTheRule) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  expect_reference(load_depth_frame(pcd.string(), std::nullopt), DepthBinning{}, *vulkan);
}

}  // namespace
}  // namespace vkp
