// The scale-adaptive filter of seed 002 (eqs. 12-16): the CPU kernel against the equations
// evaluated directly in double, and the shaders against the CPU on random planes, a Middlebury
// truth map and simulated frames.
//
// Tolerance, shader vs CPU: |a - b| <= 1e-5 * max(1, |b|). Both read the same float weights
// from one table and sum the taps in the same order with no fused multiply-add (`precise`), and
// Vulkan rounds float add and multiply correctly, so the results are expected to be identical;
// the bound allows a driver that still fuses (one rounding per tap saved, at most ~200 taps
// per pass, 2^-24 each) without hiding an indexing error, which moves a cell by whole counts.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <string>

#include "engine/stereo/yd_params.h"
#include "engine/stereo/yd_plane.h"
#include "engine/kernels/yd_plane_layout.h"
#include "equivalence_harness.h"
#include "kernels_cpu/scale_adaptive_filter.h"
#include "kernels_cpu/yd_histogram.h"
#include "test_support.h"
#include "yd_test_inputs.h"

namespace vkp {
namespace {

constexpr double kRelTolerance = 1e-5;

struct Filtered {
  std::vector<float> psi, psi_hat;
};

// Both passes in one frame, psi and psi_hat compared within `tolerance`.
test::KernelCase filter_case(const std::vector<uint32_t>& histogram, const ScaleAdaptiveTaps& taps,
                             const YdPlaneShape& plane, test::Tolerance tolerance) {
  const size_t tap_words = taps.words.size();
  test::KernelCase c;
  c.kernel = "scale_adaptive_filter";
  c.input("histogram", histogram)
      .input("taps", taps.words)
      .output("psi", plane.bytes(), test::Element::kF32, tolerance)
      .output("psi_hat", plane.bytes(), test::Element::kF32, tolerance);
  c.record = [tap_words, plane](Backend& b, test::KernelBuffers& buf, int) {
    b.scale_adaptive_filter(buf.in("histogram"), buf.in("taps"), tap_words, plane, buf.out("psi"), buf.out("psi_hat"));
  };
  return c;
}

// Both backends against the plain CPU passes.
void expect_equivalent(Backend& vulkan, const test::KernelCase& c, const Filtered& want) {
  const test::Equivalence e = test::expect_equivalent(vulkan, c);
  test::KernelRun reference = test::reference_run(c, "cpu::scale_adaptive_filter_depth + _columns");
  reference.set(c, "psi", want.psi);
  reference.set(c, "psi_hat", want.psi_hat);
  EXPECT_TRUE(test::outputs_match(c, reference, e.cpu));
  EXPECT_TRUE(test::outputs_match(c, reference, e.vulkan));
}

Filtered run_cpu_kernels(const std::vector<uint32_t>& histogram, const ScaleAdaptiveTaps& taps,
                         const YdPlaneShape& plane) {
  Filtered f{std::vector<float>(plane.cells()), std::vector<float>(plane.cells())};
  cpu::scale_adaptive_filter_depth(histogram, taps.words, plane, f.psi);
  cpu::scale_adaptive_filter_columns(f.psi, taps.words, plane, f.psi_hat);
  return f;
}

// Largest |a - b| / max(1, |b|).
double worst_relative(const std::vector<float>& a, const std::vector<float>& b) {
  double worst = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    const double e = std::abs(static_cast<double>(a[i]) - b[i]) / std::max(1.0, std::abs(static_cast<double>(b[i])));
    worst = std::max(worst, std::isnan(e) ? 1e30 : e);
  }
  return worst;
}

std::vector<uint32_t> histogram_of(const std::vector<uint16_t>& d, const ImageShape& image, const YdParams& params,
                                   const YdPlaneShape& plane) {
  std::vector<uint32_t> h(plane.cells());
  cpu::yd_histogram(d, image, yd_row_limits(params, plane), plane, h);
  return h;
}

// Psi-hat straight from eqs. 12-16 in double, weights from YdParams rather than the table.
double direct_psi_hat(const std::vector<uint32_t>& h, const YdParams& p, const YdPlaneShape& s, int b, int y) {
  auto taps_of = [&](int bin) {
    const double d = s.disparity_of_bin(bin);
    const DisparityRange r = p.thickness_range(d);
    const double k = 2 * std::sqrt(std::log(2.0));
    return std::array<double, 5>{(r.hi - d) * s.bins_per_pixel, (d - r.lo) * s.bins_per_pixel,
                                 (r.hi - d) * s.bins_per_pixel / k, (d - r.lo) * s.bins_per_pixel / k,
                                 p.body_width_px(d)};
  };
  const auto t = taps_of(b);
  const int half = static_cast<int>(std::floor(t[4] / 4));
  const double sigma_y = t[4] / (8 * std::sqrt(std::log(2.0)));
  double sum = 0;
  for (int u = -half; u <= half; ++u) {
    if (y + u < 0 || y + u >= s.columns) continue;
    const double gy = u == 0 ? 1 : std::exp(-(u / sigma_y) * (u / sigma_y));
    for (int o = -static_cast<int>(std::floor(t[1])); o <= static_cast<int>(std::floor(t[0])); ++o) {
      if (b + o < 0 || b + o >= s.bins) continue;
      const double sd = o < 0 ? t[3] : t[2];
      const double gd = o == 0 ? 1 : std::exp(-(o / sd) * (o / sd));
      sum += h[static_cast<size_t>(b + o) * s.columns + y + u] * gd * gy;
    }
  }
  return sum;
}

TEST(ScaleAdaptiveFilter, CpuKernelFollowsTheEquations) {
  const ImageShape image{120, 90};
  const YdParams params = test::yd_test_params(image);
  const YdPlaneShape plane = yd_plane_shape(image.width, 24, 4);
  const auto h = histogram_of(test::random_disparity(image, 24, 5), image, params, plane);
  const auto f = run_cpu_kernels(h, scale_adaptive_taps(params, plane), plane);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 400; ++i) {
    const int b = static_cast<int>(rng() % plane.bins), y = static_cast<int>(rng() % plane.columns);
    const double want = direct_psi_hat(h, params, plane, b, y);
    EXPECT_NEAR(f.psi_hat[static_cast<size_t>(b) * plane.columns + y], want, 1e-5 * std::max(1.0, want)) << b << "," << y;
  }
}

TEST(ScaleAdaptiveFilter, OneCountSpreadsAsTheKernel) {
  // A single count at (bin b, column y0) gives Psi-hat(b + o, y0 + u) = G_d,b+o(-o) G_y,b+o(u).
  const ImageShape image{200, 10};
  const YdParams params = test::yd_test_params(image);
  const YdPlaneShape plane = yd_plane_shape(image.width, 40, 4);
  std::vector<uint32_t> h(plane.cells(), 0);
  const int b = 80, y0 = 100;
  h[static_cast<size_t>(b) * plane.columns + y0] = 1;
  const ScaleAdaptiveTaps taps = scale_adaptive_taps(params, plane);
  const auto f = run_cpu_kernels(h, taps, plane);
  EXPECT_FLOAT_EQ(f.psi_hat[static_cast<size_t>(b) * plane.columns + y0], 1.0f);
  EXPECT_FLOAT_EQ(f.psi_hat[static_cast<size_t>(b) * plane.columns + y0 + 5], taps.column_weight(b, 5));
  EXPECT_FLOAT_EQ(f.psi_hat[static_cast<size_t>(b - 1) * plane.columns + y0 + 3],
                  taps.depth_weight(b - 1, 1) * taps.column_weight(b - 1, 3));
  EXPECT_EQ(f.psi_hat[static_cast<size_t>(b) * plane.columns + 0], 0.0f);  // beyond w_b / 4
}

TEST(ScaleAdaptiveFilter, RejectsBadArguments) {
  Backend& cpu = test::cpu_backend();
  const YdPlaneShape plane = yd_plane_shape(8, 4, 4);
  auto a = cpu.create_buffer(plane.bytes()), b = cpu.create_buffer(plane.bytes()), c = cpu.create_buffer(plane.bytes());
  auto taps = cpu.create_buffer(plane.bins * 4 * 4);
  Frame recording = cpu.begin_frame();
  EXPECT_THROW(cpu.scale_adaptive_filter(*a, *taps, plane.bins * 4 - 1, plane, *b, *c), Error);  // table too short
  EXPECT_THROW(cpu.scale_adaptive_filter(*a, *taps, plane.bins * 4 + 1, plane, *b, *c), Error);  // past the buffer
  EXPECT_THROW(cpu.scale_adaptive_filter(*a, *taps, plane.bins * 4, plane, *b, *b), Error);      // psi == psi_hat
  recording.submit();
}

struct FilterCase {
  int w, h, bins_per_pixel;
  double max_disparity;
  uint64_t seed;
};

std::string case_name(const FilterCase& c) {
  return std::to_string(c.w) + "x" + std::to_string(c.h) + "_bpp" + std::to_string(c.bins_per_pixel) + "_D" +
         std::to_string(static_cast<int>(c.max_disparity)) + "_seed" + std::to_string(c.seed);
}

void PrintTo(const FilterCase& c, std::ostream* os) { *os << case_name(c); }

class ScaleAdaptiveFilterEquivalence : public testing::TestWithParam<FilterCase> {};

TEST_P(ScaleAdaptiveFilterEquivalence, RandomPlanesMatchCpu) {
  VKP_REQUIRE_VULKAN(vulkan);
  const FilterCase& c = GetParam();
  const ImageShape image{c.w, c.h};
  const YdParams params = test::yd_test_params(image);
  const YdPlaneShape plane = yd_plane_shape(c.w, c.max_disparity, c.bins_per_pixel);
  const auto h = histogram_of(test::random_disparity(image, c.max_disparity, c.seed), image, params, plane);
  const ScaleAdaptiveTaps taps = scale_adaptive_taps(params, plane);
  expect_equivalent(*vulkan, filter_case(h, taps, plane, test::Tolerance::relative(kRelTolerance)),
                    run_cpu_kernels(h, taps, plane));
}

INSTANTIATE_TEST_SUITE_P(Sizes, ScaleAdaptiveFilterEquivalence,
                         testing::Values(FilterCase{1, 1, 4, 6, 11}, FilterCase{9, 7, 1, 10, 12},
                                         FilterCase{97, 61, 4, 40, 13}, FilterCase{320, 240, 16, 24, 14}),
                         [](const testing::TestParamInfo<FilterCase>& p) { return case_name(p.param); });

// A corrupt table (random words) must not make the shader read out of bounds, and both sides
// read the same words for it.
TEST(ScaleAdaptiveFilterEquivalenceCorrupt, CorruptTableStaysInBoundsAndAgrees) {
  VKP_REQUIRE_VULKAN(vulkan);
  const YdPlaneShape plane = yd_plane_shape(33, 6, 4);
  std::mt19937_64 rng(17);
  std::vector<uint32_t> h(plane.cells());
  for (auto& v : h) v = static_cast<uint32_t>(rng() % 50);
  ScaleAdaptiveTaps taps;
  taps.words.resize(plane.bins * 4 + 40);
  for (auto& w : taps.words) w = static_cast<uint32_t>(rng() % 5 == 0 ? rng() : rng() % 64);  // small and wild
  for (auto& w : taps.words) if (rng() % 3 == 0) w = std::bit_cast<uint32_t>(0.5f);
  // Wild weights can be NaN or huge: any NaN matches any NaN.
  test::Tolerance wild = test::Tolerance::relative(kRelTolerance);
  wild.any_nan_matches = true;
  expect_equivalent(*vulkan, filter_case(h, taps, plane, wild), run_cpu_kernels(h, taps, plane));
}

TEST(ScaleAdaptiveFilterEquivalenceReal, MiddleburyTeddyTruthMatchesCpu) {
  VKP_REQUIRE_DATA(teddy_dir, "middlebury/teddy");
  VKP_REQUIRE_VULKAN(vulkan);
  ImageShape image;
  const auto d = test::teddy_disparity(image);
  const YdParams params = test::yd_test_params(image);
  const YdPlaneShape plane = yd_plane_shape(image.width, 64, 4);
  const auto h = histogram_of(d, image, params, plane);
  const ScaleAdaptiveTaps taps = scale_adaptive_taps(params, plane);
  expect_equivalent(*vulkan, filter_case(h, taps, plane, test::Tolerance::relative(kRelTolerance)),
                    run_cpu_kernels(h, taps, plane));
}

// The whole engine entry on simulated frames: same Psi-hat from both backends.
TEST(ScaleAdaptiveFilterEquivalenceSim, SimulatedRobotFramesMatchCpu) {
  VKP_REQUIRE_VULKAN(vulkan);
  const SimDataset& ds = test::robot_thermal_dataset();
  const YdParams params = yd_params_from_rig(*ds.camera.stereo, ds.truth.ground_plane);
  ImageShape image;
  auto d = test::read_disparity_png(ds.frames[0].path("disparity"), image);
  const YdPlaneShape plane = yd_plane_shape(image.width, 96, 4);
  YdPlaneBuilder on_cpu(test::cpu_backend(), image, params, plane), on_gpu(*vulkan, image, params, plane);
  for (int f : {0, 2}) {
    d = test::read_disparity_png(ds.frames[f].path("disparity"), image);
    const YdPlane want = on_cpu.build(d), got = on_gpu.build(d);
    EXPECT_EQ(on_gpu.download_histogram(), on_cpu.download_histogram()) << f;
    EXPECT_LE(worst_relative(got.psi_hat, want.psi_hat), kRelTolerance) << f;
  }
}

}  // namespace
}  // namespace vkp
