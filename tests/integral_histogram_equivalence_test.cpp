// integral_histogram (the rows and columns shaders): both backends against kernels_cpu's plain
// reference, bit for bit, after depth_quantize in the same submission as a frame records them
// (both outputs compared, so the kernel is checked on bins known to be right); on the real
// frame, on the staging path that discrete GPUs take, and with dispatches split into many parts;
// at lattice steps 1 to 4, on sizes that the steps do and do not divide.
#include <gtest/gtest.h>

#include <string>

#include <vkpeople/io.hpp>
#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "host/vulkan/buffer.h"
#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "kernels_cpu/integral_histogram.h"
#include "test_support.h"

namespace vkp {
namespace {

// A size and seed with the default binning, or (other_binnings) with each of three binnings
// that stress the rule: one bin, 16 from 0.5 m, the maximum 64.
struct HistogramCase {
  int width, height;
  uint64_t seed;
  bool other_binnings;
  int step = 1;  // IntegralHistogramShape::step
};

std::vector<DepthBinning> binnings(const HistogramCase& c) {
  if (!c.other_binnings) return {DepthBinning{}};
  return {DepthBinning{1, 0.0f, 8.0f}, DepthBinning{16, 0.5f, 0.25f}, DepthBinning{DepthBinning::kMaxBins, 0.0f, 0.1f}};
}

std::string case_name(const HistogramCase& c) {
  return std::to_string(c.width) + "x" + std::to_string(c.height) + "_seed" + std::to_string(c.seed) +
         (c.other_binnings ? "_1_16_64bins" : "_25bins") + (c.step > 1 ? "_step" + std::to_string(c.step) : "");
}

void PrintTo(const HistogramCase& c, std::ostream* os) { *os << case_name(c); }

std::vector<uint32_t> reference_integral(const std::vector<uint8_t>& bins, const IntegralHistogramShape& shape) {
  std::vector<uint32_t> integral(shape.words());
  cpu::integral_histogram_reference(bins, shape, integral);
  return integral;
}

// depth_quantize then integral_histogram in one frame: the barrier between them matters too.
test::KernelCase chain_case(const DepthFrame& f, const DepthBinning& binning, int step = 1) {
  const IntegralHistogramShape shape{f.width, f.height, binning.bins, step};
  const int pixels = static_cast<int>(f.depth_m.size());
  test::KernelCase c;
  c.kernel = "depth_quantize + integral_histogram";
  c.input("depth", f.depth_m)
      .output("bins", depth_bins_bytes(f.depth_m.size()), test::Element::kU8)
      .output("integral", shape.bytes(), test::Element::kU32);
  c.record = [=](Backend& b, test::KernelBuffers& buf, int) {
    b.depth_quantize(buf.in("depth"), buf.out("bins"), {pixels, binning});
    b.integral_histogram(buf.out("bins"), buf.out("integral"), shape);
  };
  return c;
}

test::KernelRun chain_reference(const test::KernelCase& c, const DepthFrame& f, const DepthBinning& binning,
                                int step = 1) {
  test::KernelRun want = test::reference_run(c);
  const auto bins = test::reference_depth_bins(f, binning);
  want.set(c, "bins", bins);
  want.set(c, "integral", reference_integral(bins, {f.width, f.height, binning.bins, step}));
  return want;
}

class IntegralHistogramEquivalence : public testing::TestWithParam<HistogramCase> {};

TEST_P(IntegralHistogramEquivalence, AfterDepthQuantizeMatchesTheReference) {
  VKP_REQUIRE_VULKAN(vulkan);
  const HistogramCase& p = GetParam();
  for (const DepthBinning& binning : binnings(p)) {
    const DepthFrame f = test::random_depth_frame(p.width, p.height, p.seed, binning);
    test::KernelCase c = chain_case(f, binning, p.step);
    c.kernel += ", " + std::to_string(binning.bins) + " bins, step " + std::to_string(p.step);
    const test::Equivalence e = test::expect_equivalent(*vulkan, c);
    EXPECT_TRUE(test::outputs_match(c, chain_reference(c, f, binning, p.step), e.cpu));
  }
}

std::vector<HistogramCase> histogram_cases() {
  std::vector<HistogramCase> out;
  const std::pair<int, int> sizes[] = {{1, 1}, {7, 5}, {176, 144}, {320, 240}, {640, 480}};
  for (auto [w, h] : sizes) {
    for (uint64_t seed : {1u, 2u}) out.push_back({w, h, seed, false});
    out.push_back({w, h, 7, true});
  }
  const std::pair<int, int> lattice_sizes[] = {{1, 1}, {7, 5}, {177, 143}, {640, 480}};
  for (int step : {2, 3, 4})
    for (auto [w, h] : lattice_sizes) {
      out.push_back({w, h, 3, false, step});
      if (w < 200) out.push_back({w, h, 7, true, step});
    }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Sizes, IntegralHistogramEquivalence, testing::ValuesIn(histogram_cases()),
                         [](const testing::TestParamInfo<HistogramCase>& p) { return case_name(p.param); });

TEST(IntegralHistogramEquivalenceReal, FivePeopleMatchesBitForBit) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthFrame f = load_depth_frame(pcd.string(), std::nullopt);
  const DepthBinning binning;
  const test::KernelCase c = chain_case(f, binning);
  const test::KernelRun want = chain_reference(c, f, binning);
  const test::Equivalence e = test::expect_equivalent(*vulkan, c);
  EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
  // A sanity check on the real frame itself: people at 1.9-2.9 m, the far wall beyond 4.5 m.
  const auto last = want.get<uint32_t>(c, "integral");
  const size_t total = last.size() - binning.bins;
  EXPECT_GT(last[total + 6] + last[total + 7] + last[total + 8] + last[total + 9], 100000u) << "1.8-3.0 m bins";
  uint32_t far = 0;
  for (int b = 15; b < 22; ++b) far += last[total + b];
  EXPECT_GT(far, 30000u) << "4.5-6.6 m bins";
}

// At step 2 the lattice holds the same counts at every second pixel edge and at the far edges.
TEST(IntegralHistogramEquivalenceReal, FivePeopleAtStepTwoIsTheFullLatticeSubsampled) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthFrame f = load_depth_frame(pcd.string(), std::nullopt);
  const DepthBinning binning;
  const test::KernelCase c = chain_case(f, binning, 2);
  const test::Equivalence e = test::expect_equivalent(*vulkan, c);
  EXPECT_TRUE(test::outputs_match(c, chain_reference(c, f, binning, 2), e.cpu));
  const IntegralHistogramShape full{f.width, f.height, binning.bins, 1}, half{f.width, f.height, binning.bins, 2};
  const test::KernelCase full_case = chain_case(f, binning);
  const auto all = chain_reference(full_case, f, binning).get<uint32_t>(full_case, "integral");
  const auto got = e.cpu.get<uint32_t>(c, "integral");
  for (int j : {0, 1, 57, half.lattice_height()})
    for (int i : {0, 1, 100, half.lattice_width()})
      for (int b = 0; b < binning.bins; ++b)
        ASSERT_EQ(got[half.cell_offset(i, j) + b], all[full.cell_offset(half.pixel_x(i), half.pixel_y(j)) + b])
            << "lattice (" << i << ", " << j << ") bin " << b;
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
  const test::KernelCase c = chain_case(f, binning);
  EXPECT_TRUE(test::outputs_match(c, chain_reference(c, f, binning), test::run_case(staged, c, test::kVulkanFill)));
}

// Dispatches split into many vkCmdDispatch calls (as past maxComputeWorkGroupCount) still cover
// every invocation exactly once.
TEST(IntegralHistogramEquivalenceSplit, SplitDispatchesMatch) {
  VKP_REQUIRE_VULKAN(vulkan);
  auto& vk = dynamic_cast<VulkanBackend&>(*vulkan);
  const DepthBinning binning;
  const DepthFrame f = test::random_depth_frame(176, 144, 5, binning);
  const test::KernelCase c = chain_case(f, binning);
  vk.recorder().set_max_groups_for_testing(3);
  const test::KernelRun got = test::run_case(vk, c, test::kVulkanFill);
  vk.recorder().set_max_groups_for_testing(0);
  EXPECT_TRUE(test::outputs_match(c, chain_reference(c, f, binning), got));
}

}  // namespace
}  // namespace vkp
