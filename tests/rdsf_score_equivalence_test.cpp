// rdsf_score: the rectangle set, the Bhattacharyya feature and the look-up table by hand, then the
// CPU kernel against the shader on random models and windows (scores within 1e-4, cascade
// decisions identical), on a generated frame and the real five_people frame.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "engine/histograms/depth_histograms.h"
#include <vkpeople/io.hpp>
#include "engine/rdsf/rdsf_model.h"
#include "engine/rdsf/rdsf_rectangles.h"
#include "engine/rdsf/rdsf_window.h"
#include "sim/synthetic_depth.h"
#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "host/vulkan_backend.h"
#include "kernels_cpu/rdsf_score.h"
#include "test_support.h"

namespace vkp {
namespace {

TEST(RdsfRectangles, CountsAndPairsMatchSeed001) {
  EXPECT_EQ(rdsf::rectangles().size(), 492u);  // seed 001: Σ(9-s)(17-s) = 492
  EXPECT_EQ(rdsf::kPairs, 120786);             // C(492, 2)
  for (int p : {0, 1, 490, 491, 5000, 120785}) {
    const auto [a, b] = rdsf::pair_of(p);
    EXPECT_LT(a, b);
    EXPECT_EQ(rdsf::pair_index(a, b), p);
  }
  for (const auto& r : rdsf::rectangles()) {
    EXPECT_LE(r.cx + r.s, rdsf::kCellsX);
    EXPECT_LE(r.cy + r.s, rdsf::kCellsY);
  }
}

TEST(RdsfFeature, BhattacharyyaAndLookUpByHand) {
  const std::vector<uint32_t> a = {4, 0, 0}, b = {1, 0, 0}, c = {0, 9, 0}, d = {1, 1, 2};
  EXPECT_FLOAT_EQ(cpu::bhattacharyya(a, b), 1.0f);  // same shape, different mass
  EXPECT_FLOAT_EQ(cpu::bhattacharyya(a, c), 0.0f);  // disjoint
  // p = (1, 0, 0), q = (1/4, 1/4, 1/2): S = sqrt(1/4) = 0.5
  EXPECT_FLOAT_EQ(cpu::bhattacharyya(a, d), 0.5f);
  EXPECT_FLOAT_EQ(cpu::bhattacharyya(std::vector<uint32_t>{0, 0, 0}, d), 0.0f);  // an empty histogram
  const std::vector<float> lut = {0.0f, 1.0f, 2.0f, 3.0f};  // bin centres at 1/8, 3/8, 5/8, 7/8
  EXPECT_FLOAT_EQ(rdsf::lut_value(lut, 0.0f), 0.0f);
  EXPECT_FLOAT_EQ(rdsf::lut_value(lut, 0.25f), 0.5f);
  EXPECT_FLOAT_EQ(rdsf::lut_value(lut, 0.5f), 1.5f);
  EXPECT_FLOAT_EQ(rdsf::lut_value(lut, 1.0f), 3.0f);
}

rdsf::Model random_model(int weak, uint64_t seed, bool cascade) {
  return test::random_rdsf_model(weak, seed, -1.0f, 1.0f, cascade);
}

std::vector<rdsf::WindowCells> random_windows(int n, int width, int height, const rdsf::Model& m, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-40, width), v(-40, height), w(4, std::max(8.0, width * 0.6)), z(0.8, 7.0);
  std::vector<rdsf::WindowCells> out;
  for (int i = 0; i < n; ++i) {
    const double ww = w(rng);
    out.push_back(rdsf::window_cells({u(rng), v(rng), ww, ww * 3.0}, static_cast<float>(z(rng)), m));
  }
  return out;
}

std::vector<rdsf::WindowScore> score(Backend& be, const DepthFrame& f, const std::vector<rdsf::WindowCells>& windows,
                                     const rdsf::Model& m, bool occlusion, int step = 1) {
  DepthHistograms hist(be, f.width, f.height, m.binning, step);
  const auto packed = rdsf::pack_weak_classifiers(m);
  auto win_buf = be.create_buffer(windows.size() * sizeof(rdsf::WindowCells));
  auto weak_buf = be.create_buffer(std::max<size_t>(packed.size() * 4, 4));
  test::GuardedBuffer out(be, windows.size() * sizeof(rdsf::WindowScore));
  be.upload(*win_buf, windows.data(), windows.size() * sizeof(rdsf::WindowCells));
  if (!packed.empty()) be.upload(*weak_buf, packed.data(), packed.size() * 4);
  Frame recording = be.begin_frame();
  hist.record(f);
  be.rdsf_score(hist.integral(), hist.shape(), *win_buf, *weak_buf,
                {static_cast<int>(windows.size()), static_cast<int>(m.weak.size()), m.lut_bins, occlusion},
                out.buffer());
  recording.submit();
  EXPECT_TRUE(out.guard_intact()) << be.device().name;
  return out.download<rdsf::WindowScore>();
}

// The detector's chain in one frame: quantise, integrate, score. Scores within 1e-4 (the shader
// sums in another order where the work group splits the weak classifiers); the counts of weak
// classifiers evaluated and the cascade's decisions exactly.
test::KernelCase score_case(const DepthFrame& f, const std::vector<rdsf::WindowCells>& windows, const rdsf::Model& m,
                            bool occlusion, int step = 1) {
  const IntegralHistogramShape shape{f.width, f.height, m.binning.bins, step};
  const int pixels = static_cast<int>(f.depth_m.size());
  const rdsf::ScoreParams params{static_cast<int>(windows.size()), static_cast<int>(m.weak.size()), m.lut_bins, occlusion};
  const DepthBinning binning = m.binning;
  test::KernelCase c;
  c.kernel = "rdsf_score";
  c.input("depth", f.depth_m)
      .input("windows", windows)
      .input("weak", rdsf::pack_weak_classifiers(m))
      .output("bins", depth_bins_bytes(f.depth_m.size()), test::Element::kU8)
      .output("integral", shape.bytes(), test::Element::kU32)
      .output("scores", windows.size() * sizeof(rdsf::WindowScore),
              {test::Element::kF32, test::Element::kU32, test::Element::kU32, test::Element::kU32},
              test::Tolerance::absolute(1e-4));
  c.record = [=](Backend& b, test::KernelBuffers& buf, int) {
    b.depth_quantize(buf.in("depth"), buf.out("bins"), {pixels, binning});
    b.integral_histogram(buf.out("bins"), buf.out("integral"), shape);
    b.rdsf_score(buf.out("integral"), shape, buf.in("windows"), buf.in("weak"), params, buf.out("scores"));
  };
  return c;
}

struct ScoreCase {
  int width, height;
  bool occlusion, cascade;
  int step = 1;  // the integral's lattice (IntegralHistogramShape::step)
};

std::string case_name(const ScoreCase& c) {
  return std::to_string(c.width) + "x" + std::to_string(c.height) + (c.occlusion ? "_Weighted" : "_Plain") +
         (c.cascade ? "_Cascade" : "_NoCascade") + (c.step > 1 ? "_Step" + std::to_string(c.step) : "");
}

void PrintTo(const ScoreCase& c, std::ostream* os) { *os << case_name(c); }

class RdsfScoreEquivalence : public testing::TestWithParam<ScoreCase> {};

// Absolute histograms and relative ones (4 bins each side of the window's depth) on each case.
TEST_P(RdsfScoreEquivalence, RandomModelsAndWindowsOnAGeneratedFrame) {
  VKP_REQUIRE_VULKAN(vulkan);
  const ScoreCase& p = GetParam();
  const DepthFrame f = synthetic_depth_frame(p.width, p.height, 3);
  for (const int relative : {0, 4}) {
    // 150 weak classifiers: more than one block of any work-group size up to 128.
    rdsf::Model m = random_model(150, 5, p.cascade);
    m.relative_bins = relative;
    const int n = 300;
    const auto windows = random_windows(n, f.width, f.height, m, 9);
    test::KernelCase c = score_case(f, windows, m, p.occlusion, p.step);
    c.kernel += ", relative bins " + std::to_string(relative);
    const auto cpu = test::expect_equivalent(*vulkan, c).cpu.get<rdsf::WindowScore>(c, "scores");
    if (p.cascade && p.width >= 320) {
      int rejected = 0;
      for (const auto& s : cpu) rejected += s.rejected;
      EXPECT_GT(rejected, 0) << "the test model must make the cascade reject some windows";
      EXPECT_LT(rejected, n);
    }
  }
}

std::vector<ScoreCase> score_cases() {
  std::vector<ScoreCase> out;
  for (const bool occlusion : {false, true})
    for (const bool cascade : {false, true}) out.push_back({320, 240, occlusion, cascade});
  // Frames smaller than most windows: nearly every cell is clipped.
  out.push_back({1, 1, true, true});
  out.push_back({37, 29, true, true});
  // Window edges rounded to coarser lattices, on sizes the steps do and do not divide.
  out.push_back({320, 240, true, true, 2});
  out.push_back({321, 239, false, true, 3});
  out.push_back({37, 29, true, true, 4});
  return out;
}

// Windows whose cell edges all lie on the coarser lattice read the very same counts from it, so
// every bit of their scores is the same at step 1 and at step 2 on both backends; windows off the
// lattice score otherwise, because their edges move.
TEST(RdsfScoreLattice, WindowsOnTheLatticeScoreAlikeAtEveryStep) {
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthFrame f = synthetic_depth_frame(320, 240, 3);
  const rdsf::Model m = random_model(100, 5, true);
  std::vector<rdsf::WindowCells> even = random_windows(200, f.width, f.height, m, 9), odd = even;
  for (auto& w : even) {
    for (auto& x : w.col) x &= ~1;
    for (auto& y : w.row) y &= ~1;
  }
  for (auto& w : odd) w.col[3] |= 1;
  for (Backend* be : {&test::cpu_backend(), &*vulkan}) {
    const auto fine = score(*be, f, even, m, true, 1), coarse = score(*be, f, even, m, true, 2);
    for (size_t i = 0; i < even.size(); ++i) {
      ASSERT_EQ(std::bit_cast<uint32_t>(fine[i].score), std::bit_cast<uint32_t>(coarse[i].score)) << "window " << i;
      ASSERT_EQ(fine[i].evaluated, coarse[i].evaluated);
    }
    const auto fine_odd = score(*be, f, odd, m, true, 1), coarse_odd = score(*be, f, odd, m, true, 2);
    int differ = 0;
    for (size_t i = 0; i < odd.size(); ++i) differ += fine_odd[i].score != coarse_odd[i].score;
    EXPECT_GT(differ, 0) << "an edge off the lattice must move";
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, RdsfScoreEquivalence, testing::ValuesIn(score_cases()),
                         [](const testing::TestParamInfo<ScoreCase>& p) { return case_name(p.param); });

class RdsfScoreEquivalenceFivePeople : public testing::TestWithParam<bool> {};  // occlusion

// Relative bins 0 and 5 on each, both shader paths on each.
TEST_P(RdsfScoreEquivalenceFivePeople, BothShaderPathsMatchCpu) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthFrame f = load_depth_frame(pcd.string(), std::nullopt);
  // The shader's other path, corners read from the frame's integral (devices whose shared memory
  // cannot hold the lattice).
  VulkanOptions options = vulkan_options_from_environment();
  options.validation = true;
  options.rdsf_shared_lattice = false;
  VulkanBackend no_lattice(options);
  for (const int relative : {0, 5}) {
    rdsf::Model m = random_model(64, 7, true);
    m.relative_bins = relative;
    const auto windows = random_windows(200, f.width, f.height, m, 11);
    test::KernelCase c = score_case(f, windows, m, GetParam());
    c.kernel += ", relative bins " + std::to_string(relative);
    const test::Equivalence e = test::expect_equivalent(*vulkan, c);  // corner lattice in shared memory
    const test::KernelRun without = test::run_case(no_lattice, c, test::kVulkanFill);
    EXPECT_TRUE(test::outputs_match(c, e.cpu, without)) << "without the lattice";
  }
}

INSTANTIATE_TEST_SUITE_P(Occlusion, RdsfScoreEquivalenceFivePeople, testing::Bool(),
                         [](const testing::TestParamInfo<bool>& p) { return p.param ? "Weighted" : "Plain"; });

// An 80 x 160 frame of a wall 4 m away, with the part from (x0, y0) to the far corner at `depth`.
DepthFrame wall_with_patch(float depth, int x0, int y0) {
  DepthFrame f;
  f.width = 80;
  f.height = 160;
  f.depth_m.assign(80 * 160, 4.0f);
  for (int y = y0; y < 160; ++y)
    for (int x = x0; x < 80; ++x) f.depth_m[y * 80 + x] = depth;
  return f;
}

// A wall at 4 m behind the window's depth, with the right half of the frame 3 m further back:
// rectangle b (the whole window) sees half wall, half far background. Absolute histograms give
// S = sqrt(1/2) against the wall-only rectangle a; relative ones (5 bins = 1.5 m each side of
// the window's 4 m) drop the far half, so b is all wall and S = 1.
TEST(RdsfScore, RelativeHistogramsDropBinsFarFromTheWindow) {
  const DepthFrame f = wall_with_patch(7.0f, 40, 0);
  rdsf::Model m;
  m.window_top_fraction = 1.0f;
  rdsf::WeakClassifier w;
  w.rect_a = 0;                                                       // top-left cell: wall
  w.rect_b = static_cast<uint16_t>(rdsf::rectangles().size() - 1);  // bottom 8x8-cell square: half and half
  for (int i = 0; i < m.lut_bins; ++i) w.lut.push_back((i + 0.5f) / m.lut_bins);  // h(S) = S
  m.weak = {w};
  for (const int relative : {0, 5}) {
    m.relative_bins = relative;
    const std::vector<rdsf::WindowCells> windows = {rdsf::window_cells({0, 0, 80, 160}, 4.0f, m)};
    // The table is read between bin centres and clamped past the last one: h(1) = 1 - 0.5/K.
    const float expected = relative ? (m.lut_bins - 0.5f) / m.lut_bins : std::sqrt(0.5f);
    EXPECT_NEAR(score(test::cpu_backend(), f, windows, m, false)[0].score, expected, 1e-5) << relative;
  }
}

// A flat wall 4 m away with a box 1 m in front of the window's lower half: occlusion rate by hand.
TEST(RdsfScore, OcclusionRateWeightsTheWeakClassifier) {
  const DepthFrame f = wall_with_patch(3.0f, 0, 80);  // occluder: 1 m in front of the lower half
  rdsf::Model m;
  m.window_top_fraction = 1.0f;
  rdsf::WeakClassifier w;
  w.rect_a = static_cast<uint16_t>(rdsf::rectangles().size() - 1);  // the 8x8-cell square at the bottom
  w.rect_b = 0;                                                       // top-left cell
  w.lut.assign(m.lut_bins, 1.0f);
  m.weak = {w};
  const auto cell = rdsf::rectangles()[w.rect_a];
  ASSERT_EQ(cell.s, 8);
  ASSERT_EQ(cell.cy, 8);  // rows 8..15 of 16: exactly the occluded half
  const std::vector<rdsf::WindowCells> windows = {rdsf::window_cells({0, 0, 80, 160}, 4.0f, m)};
  EXPECT_EQ(windows[0].occluding_bins, 12u);  // bins wholly below 3.7 m: [0, 3.6)
  const auto plain = score(test::cpu_backend(), f, windows, m, false);
  const auto weighted = score(test::cpu_backend(), f, windows, m, true);
  EXPECT_FLOAT_EQ(plain[0].score, 1.0f);
  // Rect a: 80x80 px all occluded; rect b: 10x10 px none: OR = 6400 / 6500.
  EXPECT_NEAR(weighted[0].score, 1.0f - 6400.0f / 6500.0f, 1e-6);
}

}  // namespace
}  // namespace vkp
