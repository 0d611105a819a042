// Rectangle queries: the host view, the CPU kernel and the shader against brute-force counting.
#include <gtest/gtest.h>

#include <random>

#include "engine/core/error.h"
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

  Fixture(int w, int h) : frame(test::random_depth_frame(w, h, 3)), shape{w, h, 25} {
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

TEST(RectHistogramEquivalence, BackendsMatchBruteForce) {
  VKP_REQUIRE_VULKAN(vulkan);
  Fixture fx(176, 144);
  const auto rects = random_rects(176, 144, 500, 21);
  for (Backend* backend : {&test::cpu_backend(), vulkan}) {
    auto integral = backend->create_buffer(fx.shape.bytes());
    auto rect_buf = backend->create_buffer(rects.size() * sizeof(PixelRect));
    test::GuardedBuffer counts(*backend, rects.size() * 25 * sizeof(uint32_t));
    backend->upload(*integral, fx.integral.data(), fx.shape.bytes());
    backend->upload(*rect_buf, rects.data(), rects.size() * sizeof(PixelRect));
    Frame recording = backend->begin_frame();
    backend->rect_histogram(*integral, fx.shape, *rect_buf, static_cast<int>(rects.size()), counts.buffer());
    recording.submit();
    const auto got = counts.download<uint32_t>();
    EXPECT_TRUE(counts.guard_intact()) << backend->device().name;
    for (size_t r = 0; r < rects.size(); ++r) {
      const auto want = brute_force(fx.bins, 176, cpu::clip_rect(rects[r], fx.shape), 25);
      ASSERT_EQ(std::vector<uint32_t>(got.begin() + r * 25, got.begin() + (r + 1) * 25), want)
          << backend->device().name << " rectangle " << r;
    }
  }
}

// The whole stage in one submission: quantise, integrate, query, as a detector records it.
TEST(RectHistogramEquivalence, OneSubmissionChainMatchesCpu) {
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthFrame f = test::random_depth_frame(320, 240, 4);
  const IntegralHistogramShape shape{320, 240, 25};
  const auto rects = random_rects(320, 240, 64, 8);
  std::vector<std::vector<uint32_t>> results;
  for (Backend* backend : {&test::cpu_backend(), vulkan}) {
    auto depth = backend->create_buffer(f.depth_m.size() * sizeof(float));
    auto bins = backend->create_buffer(depth_bins_bytes(f.depth_m.size()));
    auto integral = backend->create_buffer(shape.bytes());
    auto rect_buf = backend->create_buffer(rects.size() * sizeof(PixelRect));
    auto counts = backend->create_buffer(rects.size() * 25 * sizeof(uint32_t));
    backend->upload(*depth, f.depth_m.data(), f.depth_m.size() * sizeof(float));
    backend->upload(*rect_buf, rects.data(), rects.size() * sizeof(PixelRect));
    Frame recording = backend->begin_frame();
    backend->depth_quantize(*depth, *bins, {static_cast<int>(f.depth_m.size()), DepthBinning{}});
    backend->integral_histogram(*bins, *integral, shape);
    backend->rect_histogram(*integral, shape, *rect_buf, static_cast<int>(rects.size()), *counts);
    const auto times = recording.submit();
    EXPECT_GE(times.size(), 3u);
    std::vector<uint32_t> out(rects.size() * 25);
    backend->download(*counts, out.data(), out.size() * 4);
    results.push_back(out);
  }
  EXPECT_EQ(results[0], results[1]);
}

}  // namespace
}  // namespace vkp
