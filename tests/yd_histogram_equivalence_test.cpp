// The Y-D histogram P(y, d) of seed 002 (eq. 8): the CPU kernel against counting by hand, and the
// shader against the CPU bit for bit on random maps, a real Middlebury truth map and simulated frames.
#include <gtest/gtest.h>

#include <numeric>
#include <string>

#include "engine/core/error.h"
#include "engine/kernels/yd_plane_layout.h"
#include "equivalence_harness.h"
#include "kernels_cpu/yd_histogram.h"
#include "test_support.h"
#include "yd_test_inputs.h"

namespace vkp {
namespace {

// Random row limits, some above the image (every row counts) and some below it (none does).
std::vector<int32_t> random_limits(int bins, int height, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int32_t> z(-3, height + 3);
  std::vector<int32_t> l(bins);
  for (auto& v : l) v = z(rng);
  return l;
}

// The kernel must clear what it does not count: the outputs start from the fill patterns.
test::KernelCase yd_case(const std::vector<uint16_t>& disparity, const ImageShape& image,
                         const std::vector<int32_t>& limits, const YdPlaneShape& plane) {
  test::KernelCase c;
  c.kernel = "yd_histogram";
  c.input("disparity", disparity, disparity_bytes(image.pixels()))
      .input("row limits", limits)
      .output("histogram", plane.bytes(), test::Element::kU32);
  c.record = [image, plane](Backend& b, test::KernelBuffers& buf, int) {
    b.yd_histogram(buf.in("disparity"), image, buf.in("row limits"), plane, buf.out("histogram"));
  };
  return c;
}

std::vector<uint32_t> run_cpu_kernel(const std::vector<uint16_t>& disparity, const ImageShape& image,
                                     const std::vector<int32_t>& limits, const YdPlaneShape& plane) {
  std::vector<uint32_t> h(plane.cells(), 7u);
  cpu::yd_histogram(disparity, image, limits, plane, h);
  return h;
}

TEST(YdHistogram, CountsEachPixelOnceByHand) {
  // 3 columns x 4 rows, quarter-pixel bins up to 2 px (bins 0..8).
  const ImageShape image{3, 4};
  const YdPlaneShape plane = yd_plane_shape(3, 2, 4);
  ASSERT_EQ(plane.bins, 9);
  const std::vector<uint16_t> d = {
      16, 0,  32,   // row 0: 1 px -> bin 4 (col 0); none; 2 px -> bin 8
      17, 18, 33,   // row 1: 1.0625 -> bin 4; 1.125 -> bin 5 (tie up); 2.0625 -> bin 8
      16, 60, 1,    // row 2: bin 4; 3.75 px -> bin 15, past the plane; 0.0625 -> bin 0
      24, 16, 32};  // row 3: 1.5 -> bin 6; bin 4; bin 8
  std::vector<int32_t> limits(9, 0);
  limits[8] = 1;  // bin 8 counts rows 1.. only
  limits[0] = 4;  // bin 0 never
  const auto h = run_cpu_kernel(d, image, limits, plane);
  std::vector<uint32_t> want(plane.cells(), 0);
  want[4 * 3 + 0] = 3;  // column 0, bin 4: rows 0, 1, 2
  want[6 * 3 + 0] = 1;
  want[5 * 3 + 1] = 1;
  want[4 * 3 + 1] = 1;
  want[8 * 3 + 2] = 2;  // rows 1 and 3 (row 0 above the limit)
  EXPECT_EQ(h, want);
}

TEST(YdHistogram, RejectsMismatchedShapes) {
  Backend& cpu = test::cpu_backend();
  auto disp = cpu.create_buffer(disparity_bytes(20));
  auto lim = cpu.create_buffer(9 * 4);
  auto hist = cpu.create_buffer(9 * 5 * 4);
  const YdPlaneShape plane = yd_plane_shape(5, 2, 4);
  EXPECT_THROW(cpu.yd_histogram(*disp, {5, 4}, *lim, plane, *hist), Error);  // outside a frame
  Frame recording = cpu.begin_frame();
  EXPECT_THROW(cpu.yd_histogram(*disp, {4, 5}, *lim, plane, *hist), Error);  // width != columns
  EXPECT_THROW(cpu.yd_histogram(*disp, {5, 5}, *lim, plane, *hist), Error);  // disparity too small
  auto small = cpu.create_buffer(9 * 4 * 4);
  EXPECT_THROW(cpu.yd_histogram(*disp, {5, 4}, *lim, plane, *small), Error);
  YdPlaneShape odd = plane;
  odd.bins_per_pixel = 3;
  EXPECT_THROW(cpu.yd_histogram(*disp, {5, 4}, *lim, odd, *hist), Error);
  recording.submit();
}

// Both backends, and the CPU backend against the plain kernel.
void expect_equivalent(Backend& vulkan, const std::vector<uint16_t>& d, const ImageShape& image,
                       const std::vector<int32_t>& limits, const YdPlaneShape& plane) {
  const test::KernelCase c = yd_case(d, image, limits, plane);
  const test::Equivalence e = test::expect_equivalent(vulkan, c);
  test::KernelRun want = test::reference_run(c, "cpu::yd_histogram");
  want.set(c, "histogram", run_cpu_kernel(d, image, limits, plane));
  EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
}

struct YdCase {
  int w, h, bins_per_pixel;
  double max_disparity;
  uint64_t seed;
};

std::string case_name(const YdCase& c) {
  return std::to_string(c.w) + "x" + std::to_string(c.h) + "_bpp" + std::to_string(c.bins_per_pixel) + "_D" +
         std::to_string(static_cast<int>(c.max_disparity)) + "_seed" + std::to_string(c.seed);
}

void PrintTo(const YdCase& c, std::ostream* os) { *os << case_name(c); }

class YdHistogramEquivalence : public testing::TestWithParam<YdCase> {};

TEST_P(YdHistogramEquivalence, RandomMapsMatchCpuBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  const YdCase& c = GetParam();
  const ImageShape image{c.w, c.h};
  const YdPlaneShape plane = yd_plane_shape(c.w, c.max_disparity, c.bins_per_pixel);
  expect_equivalent(*vulkan, test::random_disparity(image, c.max_disparity, c.seed), image,
                    random_limits(plane.bins, c.h, c.seed), plane);
}

INSTANTIATE_TEST_SUITE_P(Sizes, YdHistogramEquivalence,
                         testing::Values(YdCase{1, 1, 4, 8, 1}, YdCase{7, 5, 1, 8, 2}, YdCase{97, 61, 4, 40, 3},
                                         YdCase{160, 120, 16, 20, 4}, YdCase{321, 240, 8, 64, 5}),
                         [](const testing::TestParamInfo<YdCase>& p) { return case_name(p.param); });

TEST(YdHistogramEquivalenceReal, MiddleburyTeddyTruthMatchesCpu) {
  VKP_REQUIRE_DATA(teddy_dir, "middlebury/teddy");
  VKP_REQUIRE_VULKAN(vulkan);
  ImageShape image;
  const auto d = test::teddy_disparity(image);
  const YdPlaneShape plane = yd_plane_shape(image.width, 64, 4);
  const auto limits = yd_row_limits(test::yd_test_params(image), plane);
  const auto want = run_cpu_kernel(d, image, limits, plane);
  EXPECT_GT(std::accumulate(want.begin(), want.end(), uint64_t{0}), image.pixels() / 2);
  expect_equivalent(*vulkan, d, image, limits, plane);
}

TEST(YdHistogramEquivalenceSim, SimulatedRobotFramesMatchCpu) {
  VKP_REQUIRE_VULKAN(vulkan);
  const SimDataset& ds = test::robot_thermal_dataset();
  const YdParams params = yd_params_from_rig(*ds.camera.stereo, ds.truth.ground_plane);
  for (int f : {0, 3}) {
    ImageShape image;
    const auto d = test::read_disparity_png(ds.frames[f].path("disparity"), image);
    const YdPlaneShape plane = yd_plane_shape(image.width, 96, 4);
    const auto limits = yd_row_limits(params, plane);
    SCOPED_TRACE("frame " + std::to_string(f));
    expect_equivalent(*vulkan, d, image, limits, plane);
  }
}

}  // namespace
}  // namespace vkp
