// CPU reference vs CPU backend vs Vulkan for depth_quantize + integral_histogram: bit for bit.
#include <gtest/gtest.h>

#include <string>

#include <vkpeople/io.hpp>
#include "equivalence_support.h"
#include "host/vulkan/buffer.h"
#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "kernels_cpu/depth_quantize.h"
#include "kernels_cpu/integral_histogram.h"
#include "test_support.h"

namespace vkp {
namespace {

struct Size {
  int width, height;
};

// Shown in ctest's test names instead of the raw bytes of the parameter.
void PrintTo(const Size& s, std::ostream* os) { *os << s.width << "x" << s.height; }

std::string size_name(const testing::TestParamInfo<Size>& p) {
  return std::to_string(p.param.width) + "x" + std::to_string(p.param.height);
}

// The plain definitions of both kernels, straight from kernels_cpu's references.
test::HistogramRun reference(const DepthFrame& f, const DepthBinning& binning) {
  test::HistogramRun r;
  const std::vector<float> edges = binning.edges();
  r.bins.assign(depth_bins_bytes(f.depth_m.size()), DepthBinning::kNoBin);
  for (size_t i = 0; i < f.depth_m.size(); ++i) r.bins[i] = cpu::depth_bin_reference(f.depth_m[i], edges);
  const IntegralHistogramShape shape{f.width, f.height, binning.bins};
  r.integral.resize(shape.words());
  cpu::integral_histogram_reference(r.bins, shape, r.integral);
  r.guards_intact = true;
  return r;
}

void expect_same(const test::HistogramRun& want, const test::HistogramRun& got, const std::string& what) {
  EXPECT_TRUE(got.guards_intact) << what << ": a kernel wrote past its output";
  ASSERT_EQ(want.bins.size(), got.bins.size()) << what;
  size_t bad_bins = 0, bad_cells = 0;
  for (size_t i = 0; i < want.bins.size(); ++i) bad_bins += want.bins[i] != got.bins[i];
  ASSERT_EQ(want.integral.size(), got.integral.size()) << what;
  for (size_t i = 0; i < want.integral.size(); ++i) bad_cells += want.integral[i] != got.integral[i];
  EXPECT_EQ(bad_bins, 0u) << what << ": bins differ";
  EXPECT_EQ(bad_cells, 0u) << what << ": integral words differ";
}

class IntegralHistogramEquivalence : public testing::TestWithParam<Size> {};

TEST_P(IntegralHistogramEquivalence, RandomDepthsMatchBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthBinning binning;
  for (uint64_t seed : {1u, 2u}) {
    const DepthFrame f = test::random_depth_frame(GetParam().width, GetParam().height, seed, binning);
    const auto want = reference(f, binning);
    expect_same(want, test::run_histograms(test::cpu_backend(), f, binning), "cpu backend");
    expect_same(want, test::run_histograms(*vulkan, f, binning), "vulkan backend");
  }
}

TEST_P(IntegralHistogramEquivalence, OtherBinningsMatchBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  for (const DepthBinning binning : {DepthBinning{1, 0.0f, 8.0f}, DepthBinning{16, 0.5f, 0.25f},
                                     DepthBinning{DepthBinning::kMaxBins, 0.0f, 0.1f}}) {
    const DepthFrame f = test::random_depth_frame(GetParam().width, GetParam().height, 7, binning);
    const auto want = reference(f, binning);
    const std::string what = std::to_string(binning.bins) + " bins";
    expect_same(want, test::run_histograms(test::cpu_backend(), f, binning), "cpu backend, " + what);
    expect_same(want, test::run_histograms(*vulkan, f, binning), "vulkan backend, " + what);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, IntegralHistogramEquivalence,
                         testing::Values(Size{1, 1}, Size{7, 5}, Size{176, 144}, Size{320, 240}, Size{640, 480}),
                         size_name);

TEST(IntegralHistogramEquivalenceReal, FivePeopleMatchesBitForBit) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthFrame f = load_depth_frame(pcd.string(), std::nullopt);
  const DepthBinning binning;
  const auto want = reference(f, binning);
  expect_same(want, test::run_histograms(test::cpu_backend(), f, binning), "cpu backend");
  expect_same(want, test::run_histograms(*vulkan, f, binning), "vulkan backend");
  // A sanity check on the real frame itself: people at 1.9-2.9 m, the far wall beyond 4.5 m.
  const auto& last = want.integral;
  const size_t total = last.size() - binning.bins;
  EXPECT_GT(last[total + 6] + last[total + 7] + last[total + 8] + last[total + 9], 100000u) << "1.8-3.0 m bins";
  uint32_t far = 0;
  for (int b = 15; b < 22; ++b) far += last[total + b];
  EXPECT_GT(far, 30000u) << "4.5-6.6 m bins";
}

// The device-local + staging path that discrete GPUs take, forced on lavapipe.
TEST(IntegralHistogramEquivalenceStaging, StagedUploadsAndReadbacksMatch) {
  VKP_REQUIRE_VULKAN(shared);
  VulkanOptions options;
  options.validation = true;
  options.force_staging = true;
  VulkanBackend staged(options);
  ASSERT_TRUE(staged.staging());
  auto probe = staged.create_buffer(16);
  ASSERT_EQ(dynamic_cast<vk::DeviceBuffer&>(*probe).mapped(), nullptr) << "device buffers must not be mapped";
  const DepthBinning binning;
  const DepthFrame f = test::random_depth_frame(320, 240, 11, binning);
  expect_same(reference(f, binning), test::run_histograms(staged, f, binning), "staged vulkan backend");
}

// Dispatches split into many vkCmdDispatch calls (as past maxComputeWorkGroupCount) still cover
// every invocation exactly once.
TEST(IntegralHistogramEquivalenceSplit, SplitDispatchesMatch) {
  VKP_REQUIRE_VULKAN(vulkan);
  auto& vk = dynamic_cast<VulkanBackend&>(*vulkan);
  vk.recorder().set_max_groups_for_testing(3);
  const DepthBinning binning;
  const DepthFrame f = test::random_depth_frame(176, 144, 5, binning);
  const auto got = test::run_histograms(vk, f, binning);
  vk.recorder().set_max_groups_for_testing(0);
  expect_same(reference(f, binning), got, "vulkan backend, 3 groups per dispatch");
}

}  // namespace
}  // namespace vkp
