// plan_view_density (seed 004 eqs. 1-2): the CPU kernel against a hand-made frame whose cells and
// weights are known, the same counts for any thread count, and the shader against the CPU bit for
// bit on random depths, intrinsics and floors and on the real five_people frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>

#include <vkpeople/io.hpp>

#include "engine/core/error.h"
#include "engine/floor/floor_tracker.h"
#include "engine/kernels/plan_view_layout.h"
#include "engine/planview/plan_view_params.h"
#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "kernels_cpu/plan_view_density.h"
#include "kernels_cpu/thread_pool.h"
#include "test_support.h"

namespace vkp {
namespace {

test::KernelCase density_case(const DepthFrame& f, const PlanViewParams& p) {
  test::KernelCase c;
  c.kernel = "plan_view_density";
  c.input("depth", f.depth_m).output("density", p.grid.bytes(), test::Element::kU32);
  c.record = [p](Backend& b, test::KernelBuffers& buf, int) { b.plan_view_density(buf.in("depth"), p, buf.out("density")); };
  return c;
}

std::vector<uint32_t> run_cpu_kernel(const DepthFrame& f, const PlanViewParams& p, cpu::ThreadPool* pool = nullptr) {
  std::vector<uint32_t> d(p.grid.cells(), 7u);
  cpu::plan_view_density(f.depth_m, p, d, pool);
  return d;
}

DepthFrame frame_of(int w, int h, std::vector<float> depth) {
  DepthFrame f;
  f.width = w;
  f.height = h;
  f.depth_m = std::move(depth);
  f.source = "hand";
  return f;
}

// A level camera 1 m above the floor (up is -y), f = 100 px, principal point between the two
// columns: every reading of row 0 is 1 m above the floor, at x = -/+ 0.005 z.
TEST(PlanViewDensity, HandFrameLandsInTheCellsBelowItsPointsWithItsPixelsArea) {
  const Intrinsics k{100, 100, 0.5, 0, 2, 3};
  PlanViewParams p = plan_view_params(k, FloorPlane{{0, -1, 0, 1}}, 0.05f, 0.1f, 2.3f, 10.0f);
  ASSERT_EQ(p.grid.columns, 4);  // x_half = 10 m x 0.5 / 100 + one cell = 0.1 m
  ASSERT_FLOAT_EQ(p.grid.x0_m, -0.1f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Row 0: z = 2 at x = -0.01 and +0.01 m (columns 1 and 2, forward row 40). Row 1 (y = 0.01 z
  // below the camera): z = 3 is 0.97 m high, counted; z = 12 is beyond max_depth. Row 2 (v = 2):
  // z = 46 would be 0.08 m high but is far past max_depth; NaN is no reading.
  const DepthFrame f = frame_of(2, 3, {2.0f, 2.0f, 3.0f, 12.0f, 46.0f, nan});
  const auto d = run_cpu_kernel(f, p);
  const auto at = [&](int row, int col) { return d[static_cast<size_t>(row * p.grid.columns + col)]; };
  const uint32_t w2 = static_cast<uint32_t>(std::floor(4.0f * p.area_scale + 0.5f));
  EXPECT_EQ(at(40, 1), w2);
  EXPECT_EQ(at(40, 2), w2);
  EXPECT_EQ(at(60, 1), static_cast<uint32_t>(std::floor(9.0f * p.area_scale + 0.5f)));  // x = -0.015 at z = 3
  EXPECT_EQ(std::accumulate(d.begin(), d.end(), uint64_t{0}), uint64_t{2} * w2 + at(60, 1));
  // The weight is the area the pixel covers at its depth: (z / f)^2.
  EXPECT_NEAR(plan_view_area(at(40, 1), p), 4.0 / (100.0 * 100.0), 1e-9);
  EXPECT_NEAR(plan_view_area(at(60, 1), p), 9.0 / (100.0 * 100.0), 1e-9);
}

TEST(PlanViewDensity, TheHeightBandIsHalfOpen) {
  const Intrinsics k{100, 100, 0, 0, 1, 1};
  // Floor 1 m below a level camera; the band [1, 1.5) then holds the camera's own height.
  PlanViewParams p = plan_view_params(k, FloorPlane{{0, -1, 0, 1}}, 0.05f, 1.0f, 1.5f, 10.0f);
  const auto one = run_cpu_kernel(frame_of(1, 1, {2.0f}), p);
  EXPECT_GT(std::accumulate(one.begin(), one.end(), uint64_t{0}), 0u);
  p.max_height_m = 1.0f;
  p.min_height_m = 0.5f;
  const auto none = run_cpu_kernel(frame_of(1, 1, {2.0f}), p);
  EXPECT_EQ(std::accumulate(none.begin(), none.end(), uint64_t{0}), 0u);
}

TEST(PlanViewDensity, NoSumCanWrap) {
  // Every reading of a 640 x 480 frame at max depth in one cell (a camera looking at a pole).
  const double s = plan_view_weight_scale({640, 480}, 525, 525, 10);
  const double one = 100.0 / (525.0 * 525.0) * s;
  EXPECT_LT(one * 640 * 480 + 0.5 * 640 * 480, 4294967296.0);
}

TEST(PlanViewDensity, RejectsBadCamerasFloorsAndBuffers) {
  EXPECT_THROW(plan_view_params({0, 100, 0, 0, 2, 2}, {}, 0.05f, 0.1f, 2.3f, 10.0f), Error);
  EXPECT_THROW(plan_view_params({100, 100, 0, 0, 0, 2}, {}, 0.05f, 0.1f, 2.3f, 10.0f), Error);
  EXPECT_THROW(plan_view_params({100, 100, 0, 0, 2, 2}, FloorPlane{{0, 0, 0, 1}}, 0.05f, 0.1f, 2.3f, 10.0f), Error);
  EXPECT_THROW(plan_view_params({100, 100, 0, 0, 2, 2}, {}, 0.001f, 0.1f, 2.3f, 10.0f), Error);
  EXPECT_THROW(plan_view_params({100, 100, 0, 0, 2, 2}, {}, 0.05f, 2.3f, 0.1f, 10.0f), Error);
  EXPECT_THROW(plan_view_params({100, 100, 0, 0, 2, 2}, {}, 0.05f, 0.1f, 2.3f, 0.0f), Error);
  Backend& cpu = test::cpu_backend();
  const PlanViewParams p = plan_view_params({100, 100, 0, 0, 4, 4}, {}, 0.05f, 0.1f, 2.3f, 10.0f);
  auto depth = cpu.create_buffer(16 * 4);
  auto density = cpu.create_buffer(p.grid.bytes());
  auto small = cpu.create_buffer(p.grid.bytes() - 4);
  auto short_depth = cpu.create_buffer(15 * 4);
  EXPECT_THROW(cpu.plan_view_density(*depth, p, *density), Error);  // outside a frame
  Frame recording = cpu.begin_frame();
  EXPECT_THROW(cpu.plan_view_density(*short_depth, p, *density), Error);
  EXPECT_THROW(cpu.plan_view_density(*depth, p, *small), Error);
  PlanViewParams bad = p;
  bad.grid.columns = 0;
  EXPECT_THROW(cpu.plan_view_density(*depth, bad, *density), Error);
  bad = p;
  bad.area_scale = std::numeric_limits<float>::infinity();
  EXPECT_THROW(cpu.plan_view_density(*depth, bad, *density), Error);
  recording.submit();
}

// A random level-ish floor 0.5-3 m below the camera, tilted up to 50 degrees.
FloorPlane random_floor(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> tilt(-0.2, 0.9), roll(-0.3, 0.3), height(0.5, 3.0);
  Eigen::Vector3d up(std::sin(roll(rng)), -std::cos(tilt(rng)), std::sin(tilt(rng)));
  up.normalize();
  return FloorPlane{{up.x(), up.y(), up.z(), height(rng)}};
}

TEST(PlanViewDensity, ThreadCountDoesNotChangeTheCounts) {
  std::mt19937_64 rng(5);
  const DepthFrame f = test::random_depth_frame(320, 240, 5, DepthBinning{});
  const PlanViewParams p = plan_view_params({260, 260, 160, 120, 320, 240}, random_floor(rng), 0.05f, 0.1f, 2.3f, 9.0f);
  cpu::ThreadPool one(1), three(3);
  const auto want = run_cpu_kernel(f, p);
  EXPECT_GT(std::accumulate(want.begin(), want.end(), uint64_t{0}), 0u);
  EXPECT_EQ(run_cpu_kernel(f, p, &one), want);
  EXPECT_EQ(run_cpu_kernel(f, p, &three), want);
}

void expect_equivalent(Backend& vulkan, const DepthFrame& f, const PlanViewParams& p) {
  const test::KernelCase c = density_case(f, p);
  const test::Equivalence e = test::expect_equivalent(vulkan, c);
  test::KernelRun want = test::reference_run(c, "cpu::plan_view_density");
  want.set(c, "density", run_cpu_kernel(f, p));
  EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
}

struct DensityCase {
  int w, h;
  float cell_m;
  uint64_t seed;
};

std::string case_name(const DensityCase& c) {
  return std::to_string(c.w) + "x" + std::to_string(c.h) + "_cell" + std::to_string(static_cast<int>(c.cell_m * 1000)) +
         "mm_seed" + std::to_string(c.seed);
}

void PrintTo(const DensityCase& c, std::ostream* os) { *os << case_name(c); }

class PlanViewDensityEquivalence : public testing::TestWithParam<DensityCase> {};

TEST_P(PlanViewDensityEquivalence, RandomFramesMatchCpuBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  const DensityCase& c = GetParam();
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> focal(0.5, 1.5), centre(0.3, 0.7);
  const double fx = c.w * focal(rng), fy = fx * focal(rng);
  const Intrinsics k{fx, fy, c.w * centre(rng), c.h * centre(rng), c.w, c.h};
  const PlanViewParams p = plan_view_params(k, random_floor(rng), c.cell_m, 0.1f, 2.3f, 8.5f);
  const DepthFrame f = test::random_depth_frame(c.w, c.h, c.seed, DepthBinning{});
  if (c.w * c.h >= 1000) {  // enough readings that many land in the band, several in one cell
    const auto want = run_cpu_kernel(f, p);
    EXPECT_GT(std::count_if(want.begin(), want.end(), [](uint32_t v) { return v != 0; }), 10);
  }
  expect_equivalent(*vulkan, f, p);
}

INSTANTIATE_TEST_SUITE_P(Sizes, PlanViewDensityEquivalence,
                         testing::Values(DensityCase{1, 1, 0.05f, 1}, DensityCase{7, 5, 0.01f, 2},
                                         DensityCase{97, 61, 0.2f, 3}, DensityCase{320, 240, 0.05f, 4},
                                         DensityCase{640, 480, 0.025f, 5}),
                         [](const testing::TestParamInfo<DensityCase>& p) { return case_name(p.param); });

TEST(PlanViewDensityEquivalenceReal, FivePeopleMatchesCpu) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthFrame f = load_depth_frame(pcd.string(), std::nullopt);
  const std::optional<TrackedFloor> floor = FloorTracker().update(f);
  ASSERT_TRUE(floor.has_value());
  const PlanViewParams p = plan_view_params(*f.camera, floor->plane, 0.05f, 0.1f, 2.3f, 10.0f);
  const auto want = run_cpu_kernel(f, p);
  // Five people 2-3 m away: about 0.5 m^2 of surface each is seen above the floor.
  double area = 0;
  for (uint32_t c : want) area += plan_view_area(c, p);
  EXPECT_GT(area, 2.0);
  expect_equivalent(*vulkan, f, p);
}

}  // namespace
}  // namespace vkp
