// Seed 000's kernels: edge_gradients against the gradient worked by hand on step edges,
// integral_image against plain sums, template_scores against correlations whose value is known
// (a window equal to its template, one inverted, a flat one) and an asc code worked by hand;
// the gradient's mask on a step edge;
// then the shaders against the CPU on random images and windows and on a real Middlebury view:
// integers bit for bit, R within 1e-5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <vkpeople/io.hpp>

#include "engine/core/error.h"
#include "engine/kernels/template_layout.h"
#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "kernels_cpu/edge_gradients.h"
#include "kernels_cpu/integral_image.h"
#include "kernels_cpu/template_scores.h"
#include "test_support.h"

namespace vkp {
namespace {

using Feature = std::array<float, kTemplateFeatureLength>;

struct Planes {
  std::vector<uint16_t> vertical, horizontal;
};

Planes gradients_of(const std::vector<uint8_t>& image, const ImageShape& s) {
  Planes p{std::vector<uint16_t>(s.pixels()), std::vector<uint16_t>(s.pixels())};
  cpu::edge_gradients(image, {}, s, p.vertical, p.horizontal);
  return p;
}

std::vector<uint32_t> integral_of(const std::vector<uint16_t>& plane, const ImageShape& s) {
  std::vector<uint32_t> out(integral_image_bytes(s) / 4);
  cpu::integral_image({reinterpret_cast<const uint8_t*>(plane.data()), plane.size() * 2}, {s, IntegralInput::Plane16},
                      out);
  return out;
}

std::vector<uint32_t> integral_of(const std::vector<uint8_t>& plane, const ImageShape& s) {
  std::vector<uint32_t> out(integral_image_bytes(s) / 4);
  cpu::integral_image(plane, {s, IntegralInput::Gray8}, out);
  return out;
}

TEST(EdgeGradients, AVerticalStepIsAVerticalEdge) {
  // Columns 0-3 at 10, 4-7 at 70: Ii = 60 at columns 3 and 4, Ij = 0.
  const ImageShape s{8, 3};
  std::vector<uint8_t> img(s.pixels());
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 8; ++x) img[y * 8 + x] = x < 4 ? 10 : 70;
  const Planes p = gradients_of(img, s);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(p.vertical[y * 8 + x], (x == 3 || x == 4) ? 60 : 0) << x << "," << y;
      EXPECT_EQ(p.horizontal[y * 8 + x], 0);
    }
}

TEST(EdgeGradients, AHorizontalStepAndADiagonalGoWhereTheOrientationSays) {
  // Rows 0-1 at 0, rows 2-3 at 100: Ij = 100 at rows 1 and 2, a horizontal edge.
  const ImageShape s{3, 4};
  std::vector<uint8_t> img = {0, 0, 0, 0, 0, 0, 100, 100, 100, 100, 100, 100};
  const Planes p = gradients_of(img, s);
  EXPECT_EQ(p.horizontal[1 * 3 + 1], 100);
  EXPECT_EQ(p.vertical[1 * 3 + 1], 0);
  // |Ii| = |Ij| (orientation exactly pi/4) counts as vertical: the pixel (1, 1) of a ramp x + y.
  const ImageShape r{3, 3};
  std::vector<uint8_t> ramp = {0, 10, 20, 10, 20, 30, 20, 30, 40};
  const Planes q = gradients_of(ramp, r);
  EXPECT_EQ(q.vertical[4], cpu::integer_sqrt(20 * 20 + 20 * 20));  // floor(28.28) = 28
  EXPECT_EQ(q.vertical[4], 28);
  EXPECT_EQ(q.horizontal[4], 0);
}

TEST(EdgeGradients, AMaskKeepsTheGradientNextToItsPixelsOnly) {
  const ImageShape s{8, 3};
  std::vector<uint8_t> img(s.pixels()), mask(s.pixels(), 0);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 8; ++x) img[y * 8 + x] = x < 4 ? 10 : 70;
  mask[1 * 8 + 2] = 255;  // (2, 1): its 3x3 neighbourhood reaches column 3, not column 4
  Planes p{std::vector<uint16_t>(s.pixels()), std::vector<uint16_t>(s.pixels())};
  cpu::edge_gradients(img, mask, s, p.vertical, p.horizontal);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(p.vertical[y * 8 + x], x == 3 ? 60 : 0) << x << "," << y;
}

TEST(IntegralImage, EveryRectangleSumsItsPixels) {
  const ImageShape s{13, 9};
  std::mt19937_64 rng(3);
  std::vector<uint16_t> plane(s.pixels());
  for (auto& v : plane) v = static_cast<uint16_t>(rng() % 400);
  const std::vector<uint32_t> ii = integral_of(plane, s);
  for (int y0 = 0; y0 <= 9; y0 += 2)
    for (int x0 = 0; x0 <= 13; x0 += 3)
      for (int y1 = y0; y1 <= 9; y1 += 3)
        for (int x1 = x0; x1 <= 13; x1 += 2) {
          uint32_t want = 0;
          for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) want += plane[y * 13 + x];
          EXPECT_EQ(cpu::rect_sum(ii, 13, x0, y0, x1, y1), want);
        }
}

// The features of a window, through the CPU kernel, with the given templates.
TemplateScore score_of(const std::vector<uint16_t>& vertical, const ImageShape& s, const TemplateWindow& w,
                       const std::vector<Feature>& templates, const std::vector<uint8_t>& mask = {},
                       const std::vector<uint16_t>& horizontal = {}, const std::vector<uint16_t>& codebook = {},
                       float band_low = 2, float band_high = 2) {
  const std::vector<uint32_t> gi = integral_of(vertical, s);
  const std::vector<uint32_t> mi = integral_of(mask.empty() ? std::vector<uint8_t>(s.pixels(), 0) : mask, s);
  const std::vector<uint16_t> h = horizontal.empty() ? std::vector<uint16_t>(s.pixels(), 0) : horizontal;
  const std::vector<float> t = pack_templates(templates);
  const auto cb = pack_codebook(codebook);
  const std::vector<TemplateWindow> windows = {w};
  TemplateScoreParams p;
  p.image = s;
  p.windows = 1;
  p.templates = static_cast<int>(templates.size());
  p.asc_low = band_low;
  p.asc_high = band_high;
  p.asc_step = 1;
  p.asc_edge = 10;
  std::vector<TemplateScore> out(1);
  cpu::template_scores({gi, mi, h, windows, t, cb}, p, out);
  return out[0];
}

TEST(TemplateScores, AWindowShapedLikeItsTemplateScoresOneAndItsNegativeMinusOne) {
  // A 16 x 32 window whose column k has gradient k and row j gradient proportional to j: its
  // features are ramps, normalised 0..1. A template of the same ramps correlates 1; reversed
  // ramps -1; the pose with the ramps wins.
  const ImageShape s{20, 40};
  std::vector<uint16_t> g(s.pixels(), 0);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 16; ++x) g[(y + 4) * 20 + x + 2] = static_cast<uint16_t>(x + 2 * y);
  Feature ramp{}, reversed{};
  for (int k = 0; k < kTemplateColumns; ++k) ramp[k] = k / 15.0f, reversed[k] = 1 - k / 15.0f;
  for (int k = 0; k < kTemplateRows; ++k)
    ramp[kTemplateColumns + k] = k / 31.0f, reversed[kTemplateColumns + k] = 1 - k / 31.0f;
  const TemplateWindow w{2, 4, 16, 32};
  EXPECT_NEAR(score_of(g, s, w, {ramp}).best, 1.0, 1e-5);
  EXPECT_NEAR(score_of(g, s, w, {reversed}).best, -1.0, 1e-5);
  const TemplateScore two = score_of(g, s, w, {reversed, ramp});
  EXPECT_NEAR(two.best, 1.0, 1e-5);
  EXPECT_EQ(two.pose, 1u);
  // Half ramp, half reversed: R_H = 1, R_V = -1, R = 0.
  Feature mixed = ramp;
  for (int k = 0; k < kTemplateRows; ++k) mixed[kTemplateColumns + k] = reversed[kTemplateColumns + k];
  EXPECT_NEAR(score_of(g, s, w, {mixed}).best, 0.0, 1e-5);
  // A flat window (no gradient) correlates with nothing: R = 0.
  EXPECT_NEAR(score_of(std::vector<uint16_t>(s.pixels(), 7), s, w, {ramp}).best, 0.0, 1e-6);
}

TEST(TemplateScores, TheCorrelationIsThatOfTheNormalisedBinMeans) {
  // A 32-wide window: each column bin holds two columns, each row bin one row. Column gradient
  // c(x) = x % 3, rows flat: the horizontal feature is the means of pairs, worked here by hand.
  const ImageShape s{32, 32};
  std::vector<uint16_t> g(s.pixels());
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) g[y * 32 + x] = static_cast<uint16_t>(x % 3 + (y % 2));
  std::array<double, 16> h{};
  for (int k = 0; k < 16; ++k) h[k] = ((2 * k) % 3 + (2 * k + 1) % 3) / 2.0;
  Feature t{};
  for (int k = 0; k < kTemplateColumns; ++k) t[k] = k % 2 == 0 ? 1.0f : 0.0f;
  for (int k = 0; k < kTemplateRows; ++k) t[kTemplateColumns + k] = k % 2 == 0 ? 0.0f : 1.0f;
  // R_H by hand: zero-mean NCC of h against t's first half.
  double mh = 0, mt = 0;
  for (int k = 0; k < 16; ++k) mh += h[k] / 16, mt += t[k] / 16.0;
  double num = 0, nh = 0, nt = 0;
  for (int k = 0; k < 16; ++k) num += (h[k] - mh) * (t[k] - mt), nh += (h[k] - mh) * (h[k] - mh), nt += (t[k] - mt) * (t[k] - mt);
  const double r_h = num / std::sqrt(nh * nt);
  // Rows alternate +0/+1 across the whole window, exactly as t's second half: R_V = 1.
  EXPECT_NEAR(score_of(g, s, {0, 0, 32, 32}, {t}).best, (r_h + 1.0) / 2.0, 1e-5);
}

TEST(TemplateScores, AnAscCodeWorkedByHand) {
  // A keypoint at (10, 10) in a 24-wide window: cells of side 3 (24 / 8), the 3x3 grid spanning
  // [5.5, 14.5) around it, cell (i, j) at x from 10 + 3 (j - 1) - 1. Foreground: the top row of
  // cells and the middle cell, i.e. code bits 0, 1, 2 and 4 = 0b000010111 = 23.
  const ImageShape s{30, 30};
  std::vector<uint8_t> mask(s.pixels(), 0);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 30; ++x) {
      const bool top = y >= 6 && y < 9 && x >= 6 && x < 15;
      const bool middle = y >= 9 && y < 12 && x >= 9 && x < 12;
      mask[y * 30 + x] = top || middle ? 1 : 0;
    }
  std::vector<uint16_t> horizontal(s.pixels(), 0);
  horizontal[10 * 30 + 10] = 50;  // the one keypoint (edge threshold 10)
  const std::vector<uint16_t> g(s.pixels(), 1);
  Feature t{};
  t[0] = 1;
  t[kTemplateColumns] = 1;
  const TemplateWindow w{4, 4, 24, 24};
  // Band (-3, 3]: asc always taken. The code 23 is in the codebook {5, 23, 100}: one kind found.
  const TemplateScore in_book = score_of(g, s, w, {t}, mask, horizontal, {5, 23, 100}, -3, 3);
  EXPECT_EQ(in_book.keypoints, 1u);
  EXPECT_EQ(in_book.asc_kinds, 1u);
  EXPECT_EQ(score_of(g, s, w, {t}, mask, horizontal, {5, 22, 100}, -3, 3).asc_kinds, 0u);
  // Outside the band nothing is taken.
  const TemplateScore outside = score_of(g, s, w, {t}, mask, horizontal, {23}, 2, 2);
  EXPECT_EQ(outside.keypoints, 0u);
  EXPECT_EQ(outside.asc_kinds, 0u);
  // And the code set says 23 alone.
  const std::vector<uint32_t> mi = integral_of(mask, s);
  TemplateScoreParams p;
  p.image = s;
  p.templates = 1;
  p.asc_step = 1;
  p.asc_edge = 10;
  uint32_t keypoints = 0;
  const auto set = cpu::asc_code_set({{}, mi, horizontal, {}, {}, {}}, p, w, &keypoints);
  for (int c = 0; c < kAscCodes; ++c) EXPECT_EQ((set[c / 32] >> (c % 32)) & 1u, c == 23 ? 1u : 0u) << c;
}

TEST(TemplateScores, BadTablesAreRefused) {
  EXPECT_THROW(pack_codebook(std::vector<uint16_t>{3, 3}), Error);
  EXPECT_THROW(pack_codebook(std::vector<uint16_t>{512}), Error);
  EXPECT_THROW(pack_templates(std::vector<Feature>{}), Error);
  TemplateScoreParams p;
  p.templates = 0;
  EXPECT_THROW(p.validate(), Error);
}

// --- CPU against Vulkan ---

std::vector<uint8_t> random_image(const ImageShape& s, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<uint8_t> img(s.pixels());
  // Blocks of constant grey with noise: edges of every orientation and flat runs.
  const int block = 5 + static_cast<int>(seed % 7);
  std::vector<uint8_t> levels(static_cast<size_t>((s.width / block + 1) * (s.height / block + 1)));
  for (auto& l : levels) l = static_cast<uint8_t>(rng() % 256);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const int v = levels[(y / block) * (s.width / block + 1) + x / block] + static_cast<int>(rng() % 9) - 4;
      img[static_cast<size_t>(y) * s.width + x] = static_cast<uint8_t>(std::clamp(v, 0, 255));
    }
  return img;
}

std::vector<TemplateWindow> random_windows(const ImageShape& s, int n, std::mt19937_64& rng) {
  std::vector<TemplateWindow> out;
  for (int i = 0; i < n; ++i) {
    const int w = 1 + static_cast<int>(rng() % static_cast<uint64_t>(s.width));
    const int h = 1 + static_cast<int>(rng() % static_cast<uint64_t>(s.height));
    out.push_back({static_cast<int32_t>(rng() % static_cast<uint64_t>(s.width - w + 1)),
                   static_cast<int32_t>(rng() % static_cast<uint64_t>(s.height - h + 1)), w, h});
  }
  return out;
}

test::KernelCase template_case(const std::vector<uint8_t>& image, const std::vector<uint8_t>& mask, const ImageShape& s,
                               const std::vector<TemplateWindow>& windows, const std::vector<float>& templates,
                               const std::array<uint32_t, kCodebookWords>& codebook, TemplateScoreParams p,
                               bool mask_gradients) {
  test::KernelCase c;
  c.kernel = "edge_gradients + integral_image + template_scores";
  p.image = s;
  p.windows = static_cast<int>(windows.size());
  p.templates = static_cast<int>(templates.size() / kTemplateFeatureLength);
  c.input("image", image, gray_bytes(s.pixels()))
      .input("mask", mask, gray_bytes(s.pixels()))
      .input("windows", windows, std::max<size_t>(16, windows.size() * sizeof(TemplateWindow)))
      .input("templates", templates)
      .input("codebook", std::vector<uint32_t>(codebook.begin(), codebook.end()))
      .output("vertical", edge_plane_bytes(s.pixels()), test::Element::kU16)
      .output("horizontal", edge_plane_bytes(s.pixels()), test::Element::kU16)
      .output("gradient_integral", integral_image_bytes(s), test::Element::kU32)
      .output("mask_integral", integral_image_bytes(s), test::Element::kU32)
      .output("scores", std::max<size_t>(16, windows.size() * sizeof(TemplateScore)),
              {test::Element::kF32, test::Element::kU32, test::Element::kU32, test::Element::kU32},
              test::Tolerance::absolute(1e-5));
  c.record = [s, p, mask_gradients](Backend& b, test::KernelBuffers& buf, int) {
    b.edge_gradients(buf.in("image"), mask_gradients ? &buf.in("mask") : nullptr, buf.out("vertical"),
                     buf.out("horizontal"), s);
    b.integral_image(buf.out("vertical"), buf.out("gradient_integral"), {s, IntegralInput::Plane16});
    b.integral_image(buf.in("mask"), buf.out("mask_integral"), {s, IntegralInput::Gray8});
    b.template_scores(buf.out("gradient_integral"), buf.out("mask_integral"), buf.out("horizontal"), buf.in("windows"),
                      buf.in("templates"), buf.in("codebook"), p, buf.out("scores"));
  };
  return c;
}

std::vector<float> random_templates(int n, std::mt19937_64& rng) {
  std::vector<Feature> f(static_cast<size_t>(n));
  for (Feature& t : f)
    for (float& v : t) v = static_cast<float>(rng() % 1000) / 999.0f;
  return pack_templates(f);
}

std::array<uint32_t, kCodebookWords> random_codebook(std::mt19937_64& rng) {
  std::vector<uint16_t> codes;
  while (codes.size() < 15) {
    const uint16_t c = static_cast<uint16_t>(rng() % kAscCodes);
    if (std::find(codes.begin(), codes.end(), c) == codes.end()) codes.push_back(c);
  }
  return pack_codebook(codes);
}

struct Case {
  int w, h, windows;
  uint64_t seed;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.w << "x" << c.h << "_" << c.windows << "_seed" << c.seed; }

void run_case(const Case& k, float low, float high) {
  VKP_REQUIRE_VULKAN(vulkan);
  const ImageShape s{k.w, k.h};
  std::mt19937_64 rng(k.seed);
  const std::vector<uint8_t> img = random_image(s, k.seed);
  // A mask of blobs: thresholded blocks of another random image.
  std::vector<uint8_t> mask = random_image(s, k.seed + 77);
  for (auto& v : mask) v = v > 140 ? 1 : 0;
  TemplateScoreParams p;
  p.asc_low = low;
  p.asc_high = high;
  p.asc_step = 1 + static_cast<int>(k.seed % 3);
  p.asc_edge = 8;
  test::expect_equivalent(*vulkan, template_case(img, mask, s, random_windows(s, k.windows, rng),
                                                 random_templates(1 + static_cast<int>(k.seed % 4), rng),
                                                 random_codebook(rng), p, k.seed % 2 == 1));
}

class EdgeGradientsEquivalence : public testing::TestWithParam<Case> {};
class IntegralImageEquivalence : public testing::TestWithParam<Case> {};
class TemplateScoresEquivalence : public testing::TestWithParam<Case> {};

TEST_P(EdgeGradientsEquivalence, RandomImagesMatchCpuBitForBit) { run_case(GetParam(), 2, 2); }
TEST_P(IntegralImageEquivalence, RandomImagesMatchCpuBitForBit) { run_case(GetParam(), -3, 3); }
// The band (-0.1, 0.3]: some windows take asc descriptors, some not.
TEST_P(TemplateScoresEquivalence, RandomWindowsMatchCpu) { run_case(GetParam(), -0.1f, 0.3f); }

const auto kCases = testing::Values(Case{1, 1, 1, 1}, Case{7, 5, 9, 2}, Case{97, 61, 300, 3}, Case{320, 240, 800, 4},
                                    Case{640, 480, 400, 5});
std::string case_name(const testing::TestParamInfo<Case>& p) {
  return std::to_string(p.param.w) + "x" + std::to_string(p.param.h) + "_seed" + std::to_string(p.param.seed);
}
INSTANTIATE_TEST_SUITE_P(Sizes, EdgeGradientsEquivalence, kCases, case_name);
INSTANTIATE_TEST_SUITE_P(Sizes, IntegralImageEquivalence, kCases, case_name);
INSTANTIATE_TEST_SUITE_P(Sizes, TemplateScoresEquivalence, kCases, case_name);

TEST(TemplateKernelsEquivalenceReal, MiddleburyTeddyMatchesCpu) {
  VKP_REQUIRE_DATA(left, "middlebury/teddy/im2.png");
  VKP_REQUIRE_VULKAN(vulkan);
  const GrayImage g = read_gray_image(left.string());
  // The bright half of the view as the foreground: real edges, real blobs.
  std::vector<uint8_t> mask(g.pixels.size());
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = g.pixels[i] > 120 ? 1 : 0;
  std::mt19937_64 rng(21);
  TemplateScoreParams p;
  p.asc_low = -3;
  p.asc_high = 3;
  const test::KernelCase c = template_case(g.pixels, mask, g.shape, random_windows(g.shape, 500, rng),
                                           random_templates(3, rng), random_codebook(rng), p, true);
  const test::Equivalence e = test::expect_equivalent(*vulkan, c);
  // The real view has strong horizontal edges: most windows took keypoints.
  const std::vector<TemplateScore> scores = e.cpu.get<TemplateScore>(c, "scores");
  const auto with_keypoints =
      std::count_if(scores.begin(), scores.end(), [](const TemplateScore& t) { return t.keypoints > 0; });
  EXPECT_GT(with_keypoints, 250);
}

}  // namespace
}  // namespace vkp
