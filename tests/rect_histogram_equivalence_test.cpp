// Rectangle queries: the host view, the CPU kernel and the shader against brute-force counting.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "engine/core/error.h"
#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "kernels_cpu/depth_quantize.h"
#include "kernels_cpu/integral_histogram.h"
#include "kernels_cpu/rect_histogram.h"
#include "test_support.h"

namespace vkp {
namespace {

std::vector<uint32_t> brute_force(const std::vector<uint8_t>& bins, int width, const PixelRect& r, int nbins) {
  std::vector<uint32_t> c(nbins, 0);
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x)
      if (bins[static_cast<size_t>(y) * width + x] < nbins) ++c[bins[static_cast<size_t>(y) * width + x]];
  return c;
}

std::vector<PixelRect> random_rects(int w, int h, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> xs(-20, w + 20), ys(-20, h + 20);
  std::vector<PixelRect> r(n);
  for (auto& q : r) q = {xs(rng), ys(rng), xs(rng), ys(rng)};  // some inverted, some outside
  r[0] = {0, 0, w, h};
  r[1] = {0, 0, 0, 0};
  r[2] = {w - 1, h - 1, w, h};
  return r;
}

struct Fixture {
  DepthBinning binning;
  DepthFrame frame;
  std::vector<uint8_t> bins;
  std::vector<uint32_t> integral;
  IntegralHistogramShape shape;

  Fixture(int w, int h, uint64_t seed = 3, int step = 1)
      : frame(test::random_depth_frame(w, h, seed)), shape{w, h, 25, step} {
    bins.resize(depth_bins_bytes(frame.depth_m.size()));
    cpu::depth_quantize(frame.depth_m, binning, bins);
    integral.resize(shape.words());
    cpu::integral_histogram(bins, shape, integral);
  }
};

TEST(RectHistogram, HostViewMatchesBruteForce) {
  Fixture fx(97, 61);
  const IntegralHistogramView view(fx.shape, fx.integral);
  std::vector<uint32_t> got(25);
  for (const PixelRect& raw : random_rects(97, 61, 300, 9)) {
    const PixelRect r = cpu::clip_rect(raw, fx.shape);
    view.rect_counts(r, got);
    EXPECT_EQ(got, brute_force(fx.bins, 97, r, 25));
  }
}

TEST(RectHistogram, HostViewRejectsRectanglesOutsideTheImage) {
  Fixture fx(10, 10);
  const IntegralHistogramView view(fx.shape, fx.integral);
  std::vector<uint32_t> out(25);
  EXPECT_THROW(view.rect_counts({-1, 0, 5, 5}, out), Error);
  EXPECT_THROW(view.rect_counts({0, 0, 11, 5}, out), Error);
  EXPECT_THROW(view.rect_counts({5, 0, 4, 5}, out), Error);
}

TEST(RectHistogram, CountsOfAWholeFrameFillPastUint16) {
  // 640x480 of one depth: 307200 in one bin, beyond uint16, which is why counts are uint32.
  DepthFrame f;
  f.width = 640;
  f.height = 480;
  f.depth_m.assign(640 * 480, 2.0f);
  std::vector<uint8_t> bins(depth_bins_bytes(f.depth_m.size()));
  cpu::depth_quantize(f.depth_m, DepthBinning{}, bins);
  const IntegralHistogramShape shape{640, 480, 25};
  std::vector<uint32_t> integral(shape.words());
  cpu::integral_histogram(bins, shape, integral);
  std::vector<uint32_t> c(25);
  IntegralHistogramView(shape, integral).rect_counts({0, 0, 640, 480}, c);
  EXPECT_EQ(c[6], 307200u);
}

struct RectCase {
  int width, height;
  int rects;
  uint64_t seed;
  int step = 1;  // IntegralHistogramShape::step
};

// A clipped rectangle's edges as the lattice rounds them.
PixelRect on_lattice(const PixelRect& r, const IntegralHistogramShape& s) {
  return {s.pixel_x(s.lattice_x(r.x0)), s.pixel_y(s.lattice_y(r.y0)), s.pixel_x(s.lattice_x(r.x1)),
          s.pixel_y(s.lattice_y(r.y1))};
}

std::string case_name(const RectCase& c) {
  return std::to_string(c.width) + "x" + std::to_string(c.height) + "_" + std::to_string(c.rects) + "rects_seed" +
         std::to_string(c.seed) + (c.step > 1 ? "_step" + std::to_string(c.step) : "");
}

void PrintTo(const RectCase& c, std::ostream* os) { *os << case_name(c); }

class RectHistogramEquivalence : public testing::TestWithParam<RectCase> {};

// The kernel alone on a host-built integral: rectangles inverted, empty, outside or straddling
// the image are clipped alike, and every count equals counting the pixels.
TEST_P(RectHistogramEquivalence, BackendsMatchBruteForce) {
  VKP_REQUIRE_VULKAN(vulkan);
  const RectCase& p = GetParam();
  Fixture fx(p.width, p.height, p.seed, p.step);
  const auto rects = random_rects(p.width, p.height, p.rects, p.seed + 18);
  const int count = static_cast<int>(rects.size());
  test::KernelCase c;
  c.kernel = "rect_histogram";
  c.input("integral", fx.integral).input("rects", rects).output("counts", rects.size() * 25 * 4, test::Element::kU32);
  c.record = [&](Backend& b, test::KernelBuffers& buf, int) {
    b.rect_histogram(buf.in("integral"), fx.shape, buf.in("rects"), count, buf.out("counts"));
  };
  const test::Equivalence e = test::expect_equivalent(*vulkan, c);
  test::KernelRun want = test::reference_run(c, "brute force");
  std::vector<uint32_t> counts;
  for (const PixelRect& r : rects) {
    const auto one = brute_force(fx.bins, p.width, on_lattice(cpu::clip_rect(r, fx.shape), fx.shape), 25);
    counts.insert(counts.end(), one.begin(), one.end());
  }
  want.set(c, "counts", counts);
  EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
}

INSTANTIATE_TEST_SUITE_P(Sizes, RectHistogramEquivalence,
                         testing::Values(RectCase{1, 1, 3, 1}, RectCase{7, 5, 40, 2}, RectCase{97, 61, 300, 3},
                                         RectCase{176, 144, 500, 3}, RectCase{640, 480, 2000, 4},
                                         RectCase{7, 5, 40, 2, 2}, RectCase{97, 61, 300, 3, 2},
                                         RectCase{97, 61, 300, 5, 3}, RectCase{640, 480, 2000, 4, 4}),
                         [](const testing::TestParamInfo<RectCase>& p) { return case_name(p.param); });

// The whole stage in one submission: quantise, integrate, query, as a detector records it.
TEST(RectHistogramEquivalenceChain, OneSubmissionMatchesCpu) {
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthFrame f = test::random_depth_frame(320, 240, 4);
  const IntegralHistogramShape shape{320, 240, 25};
  const auto rects = random_rects(320, 240, 64, 8);
  const int count = static_cast<int>(rects.size());
  test::KernelCase c;
  c.kernel = "depth_quantize + integral_histogram + rect_histogram";
  c.input("depth", f.depth_m)
      .input("rects", rects)
      .output("bins", depth_bins_bytes(f.depth_m.size()), test::Element::kU8)
      .output("integral", shape.bytes(), test::Element::kU32)
      .output("counts", rects.size() * 25 * 4, test::Element::kU32);
  c.record = [&](Backend& b, test::KernelBuffers& buf, int) {
    b.depth_quantize(buf.in("depth"), buf.out("bins"), {static_cast<int>(f.depth_m.size()), DepthBinning{}});
    b.integral_histogram(buf.out("bins"), buf.out("integral"), shape);
    b.rect_histogram(buf.out("integral"), shape, buf.in("rects"), count, buf.out("counts"));
  };
  const test::Equivalence e = test::expect_equivalent(*vulkan, c);
  EXPECT_GE(e.cpu.times.size(), 3u);
  EXPECT_GE(e.vulkan.times.size(), 3u);
}

}  // namespace
}  // namespace vkp
