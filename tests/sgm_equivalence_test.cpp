// Semi-global matching: the CPU kernels against the recurrence written out directly, the
// shaders against the CPU bit for bit (cost, sum, both maps), and the matcher on a real pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <random>
#include <string>
#include <vector>

#include "engine/kernels/backend.h"
#include "engine/core/error.h"
#include "engine/kernels/census.h"
#include "engine/stereo/sgm_matcher.h"
#include "engine/stereo/stereo_image.h"
#include "equivalence_harness.h"
#include "kernels_cpu/census_transform.h"
#include "kernels_cpu/sgm_aggregate.h"
#include "kernels_cpu/sgm_cost.h"
#include "kernels_cpu/sgm_select.h"
#include "test_support.h"

namespace vkp {
namespace {

// A textured left view and a right view that sees it shifted by a disparity that changes
// across the image (two planes and a step), with some noise and a few saturated pixels.
StereoPair random_pair(const ImageShape& s, int max_d, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> grey(0, 255), noise(-6, 6), coin(0, 49);
  const int wide = s.width + max_d;
  std::vector<uint8_t> scene(static_cast<size_t>(wide) * s.height);
  for (auto& v : scene) v = static_cast<uint8_t>(coin(rng) == 0 ? 255 : grey(rng));
  StereoPair pair{{s, std::vector<uint8_t>(s.pixels())}, {s, std::vector<uint8_t>(s.pixels())}};
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int d = x < s.width / 2 ? max_d / 3 : std::min(max_d - 1, max_d / 3 + 1 + (y * max_d) / (2 * s.height));
      const size_t at = static_cast<size_t>(y) * s.width + x;
      pair.left.pixels[at] = scene[static_cast<size_t>(y) * wide + x + max_d];
      pair.right.pixels[at] =
          static_cast<uint8_t>(std::clamp(scene[static_cast<size_t>(y) * wide + x + max_d - d] + noise(rng), 0, 255));
    }
  }
  return pair;
}

std::vector<uint32_t> census_of(const GrayImage& g) {
  std::vector<uint32_t> c(g.shape.pixels() * kCensusWords);
  cpu::census_transform(g.pixels, g.shape, c);
  return c;
}

std::vector<uint8_t> cost_of(const StereoPair& pair, int D) {
  std::vector<uint8_t> cost(sgm_cost_bytes(pair.left.shape.pixels(), D));
  cpu::sgm_cost(census_of(pair.left), census_of(pair.right), {pair.left.shape, D}, cost);
  return cost;
}

// The recurrence of kernels_cpu/sgm_aggregate.h written out directly: pixels visited in an
// order in which p - r always comes first, with no notion of scanlines.
std::vector<uint16_t> brute_force_sum(const std::vector<uint8_t>& cost, const SgmAggregateParams& p) {
  const int W = p.shape.width, H = p.shape.height, D = p.disparities;
  std::vector<int> sum(cost.size(), 0), L(cost.size());
  for (int i = 0; i < p.paths; ++i) {
    const auto r = cpu::kSgmDirections[i];
    for (int yi = 0; yi < H; ++yi) {
      const int y = r.dy >= 0 ? yi : H - 1 - yi;
      for (int xi = 0; xi < W; ++xi) {
        const int x = r.dx >= 0 ? xi : W - 1 - xi;
        const size_t at = (static_cast<size_t>(y) * W + x) * D;
        const int px = x - r.dx, py = y - r.dy;
        const bool has_prev = px >= 0 && px < W && py >= 0 && py < H;
        const size_t pat = has_prev ? (static_cast<size_t>(py) * W + px) * D : 0;
        int prev_min = 1 << 30;
        for (int d = 0; d < D && has_prev; ++d) prev_min = std::min(prev_min, L[pat + d]);
        for (int d = 0; d < D; ++d) {
          int l = cost[at + d];
          if (has_prev) {
            int best = std::min(L[pat + d], prev_min + p.p2);
            if (d > 0) best = std::min(best, L[pat + d - 1] + p.p1);
            if (d + 1 < D) best = std::min(best, L[pat + d + 1] + p.p1);
            l += best - prev_min;
          }
          L[at + d] = l;
          sum[at + d] += l;
        }
      }
    }
  }
  return {sum.begin(), sum.end()};
}

TEST(SgmAggregate, MatchesTheRecurrenceWrittenOut) {
  const struct {
    ImageShape shape;
    int D;
  } cases[] = {{{1, 1}, 4}, {{7, 5}, 8}, {{13, 9}, 12}, {{4, 17}, 16}};
  uint64_t seed = 11;
  for (const auto& c : cases) {
    const auto cost = cost_of(random_pair(c.shape, c.D, seed++), c.D);
    for (int paths : {4, 8}) {
      const SgmAggregateParams p{c.shape, c.D, 7, 90, paths};
      std::vector<uint16_t> sum(cost.size());
      cpu::sgm_aggregate(cost, p, sum);
      EXPECT_EQ(sum, brute_force_sum(cost, p)) << c.shape.width << "x" << c.shape.height << " paths " << paths;
    }
  }
}

TEST(SgmAggregate, DiagonalScanlinesCoverEveryPixelOnce) {
  for (const ImageShape s : {ImageShape{1, 1}, ImageShape{5, 3}, ImageShape{2, 7}}) {
    for (const auto& r : cpu::kSgmDirections) {
      std::vector<int> hits(s.pixels(), 0);
      for (int line = 0; line < cpu::sgm_line_count(r, s); ++line)
        for (auto q = cpu::sgm_line_start(r, s, line); q.x >= 0 && q.x < s.width && q.y >= 0 && q.y < s.height;
             q.x += r.dx, q.y += r.dy)
          ++hits[static_cast<size_t>(q.y) * s.width + q.x];
      EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), static_cast<long>(s.pixels())) << r.dx << "," << r.dy;
    }
  }
}

TEST(SgmCost, IsTheHammingDistanceOfCensusCodes) {
  const ImageShape s{23, 6};
  const auto pair = random_pair(s, 8, 5);
  const auto cl = census_of(pair.left), cr = census_of(pair.right);
  const auto cost = cost_of(pair, 8);
  for (int x : {0, 3, 7, 8, 22})
    for (int d = 0; d < 8; ++d) {
      const size_t p = 3 * 23 + x, q = 3 * 23 + std::max(x - d, 0);
      const int want = std::popcount(cl[2 * p] ^ cr[2 * q]) + std::popcount(cl[2 * p + 1] ^ cr[2 * q + 1]);
      EXPECT_EQ(cost[p * 8 + d], want) << x << " " << d;
    }
}

TEST(SgmSelect, UniquenessAndSubPixelOffsetOnHandMadeSums) {
  // A parabola through (2, 30), (3, 20), (4, 26) has its vertex 0.125 px right of 3: 16*3 + 2.
  std::vector<uint16_t> s{60, 45, 30, 20, 26, 40, 50, 60};
  EXPECT_EQ(cpu::sgm_left_disparity(s, 10), 50);
  // Symmetric neighbours: no offset.
  s = {60, 45, 30, 20, 30, 40, 50, 60};
  EXPECT_EQ(cpu::sgm_left_disparity(s, 10), 48);
  // A rival 3 px away within 10%: ambiguous at uniqueness 10, accepted at 0.
  s[6] = 21;
  EXPECT_EQ(cpu::sgm_left_disparity(s, 10), 0);
  EXPECT_EQ(cpu::sgm_left_disparity(s, 0), 48);
  // The minimum at the last disparity: no parabola, whole pixels.
  s = {60, 45, 30, 28, 26, 24, 22, 20};
  EXPECT_EQ(cpu::sgm_left_disparity(s, 0), 7 * 16);
  // Ties go to the smaller disparity.
  s = {60, 20, 30, 40, 40, 30, 20, 60};
  EXPECT_EQ(cpu::sgm_left_disparity(s, 0) / 16, 1);
}

TEST(SgmSelect, RightMapIsTheWinnerAlongEachRightPixelsDiagonal) {
  const ImageShape s{29, 5};
  const int D = 12;
  const auto cost = cost_of(random_pair(s, D, 77), D);
  std::vector<uint16_t> sum(cost.size()), left(s.pixels()), right(s.pixels());
  cpu::sgm_aggregate(cost, {s, D, 20, 80, 4}, sum);
  const SgmSelectParams p{s, D, 0};
  cpu::sgm_select(sum, p, left, right);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      ASSERT_EQ(right[static_cast<size_t>(y) * s.width + x], cpu::sgm_right_disparity(sum, p, x, y)) << x << "," << y;
}

TEST(SgmKernels, RejectBadArguments) {
  Backend& cpu = test::cpu_backend();
  const ImageShape s{8, 4};
  auto census = cpu.create_buffer(census_bytes(s.pixels()));
  auto cost = cpu.create_buffer(sgm_cost_bytes(s.pixels(), 16));
  auto sum = cpu.create_buffer(sgm_sum_bytes(s.pixels(), 16));
  auto left = cpu.create_buffer(disparity_bytes(s.pixels()));
  auto right = cpu.create_buffer(disparity_bytes(s.pixels()));
  EXPECT_THROW(cpu.sgm_cost(*census, *census, *cost, {s, 16}), Error);  // outside a frame
  Frame recording = cpu.begin_frame();
  EXPECT_THROW(cpu.sgm_cost(*census, *census, *cost, {s, 18}), Error);  // not a multiple of 4
  EXPECT_THROW(cpu.sgm_cost(*census, *census, *cost, {s, 32}), Error);  // volume too small
  EXPECT_THROW(cpu.sgm_aggregate(*cost, *sum, {s, 16, 10, 120, 6}), Error);
  EXPECT_THROW(cpu.sgm_aggregate(*cost, *sum, {s, 16, 130, 120, 8}), Error);  // P1 > P2
  EXPECT_THROW(cpu.sgm_aggregate(*cost, *sum, {s, 16, 10, kSgmMaxP2 + 1, 8}), Error);
  EXPECT_THROW(cpu.sgm_aggregate(*sum, *cost, {s, 16, 10, 120, 8}), Error);  // sum buffer too small
  EXPECT_THROW(cpu.sgm_select(*sum, *left, right.get(), {s, 16, 100}), Error);
  EXPECT_THROW(cpu.sgm_select(*sum, *left, left.get(), {s, 16, 10}), Error);
  recording.submit();
  SgmParams bad;
  bad.disparities = 30;
  EXPECT_THROW(SgmMatcher(cpu, s, bad), Error);
  SgmMatcher matcher(cpu, s, SgmParams{});
  const GrayImage other{{9, 4}, std::vector<uint8_t>(36)};
  EXPECT_THROW(matcher.match(other, other), Error);
}

struct SgmCase {
  ImageShape shape;
  int disparities;
  uint64_t seed;
};

std::string case_name(const SgmCase& c) {
  return std::to_string(c.shape.width) + "x" + std::to_string(c.shape.height) + "_D" + std::to_string(c.disparities) +
         "_seed" + std::to_string(c.seed);
}

void PrintTo(const SgmCase& c, std::ostream* os) { *os << case_name(c); }

// 1x1, odd sizes, and the smallest and largest disparity counts a work group splits differently.
const SgmCase kSgmCases[] = {{{1, 1}, 4, 40}, {{5, 3}, 8, 41}, {{37, 21}, 16, 42}, {{64, 48}, 32, 43}};

std::string sgm_case_name(const testing::TestParamInfo<SgmCase>& p) { return case_name(p.param); }

std::vector<uint16_t> sum_of(const std::vector<uint8_t>& cost, const SgmAggregateParams& p) {
  std::vector<uint16_t> sum(cost.size());
  cpu::sgm_aggregate(cost, p, sum);
  return sum;
}

class SgmCostEquivalence : public testing::TestWithParam<SgmCase> {};

TEST_P(SgmCostEquivalence, CensusCodesToCostBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  const SgmCase& p = GetParam();
  const StereoPair pair = random_pair(p.shape, p.disparities, p.seed);
  const SgmCostParams params{p.shape, p.disparities};
  test::KernelCase c;
  c.kernel = "sgm_cost";
  c.input("census left", census_of(pair.left))
      .input("census right", census_of(pair.right))
      .output("cost", sgm_cost_bytes(p.shape.pixels(), p.disparities), test::Element::kU8);
  c.record = [params](Backend& b, test::KernelBuffers& buf, int) {
    b.sgm_cost(buf.in("census left"), buf.in("census right"), buf.out("cost"), params);
  };
  const test::Equivalence e = test::expect_equivalent(*vulkan, c);
  EXPECT_EQ(e.cpu.get<uint8_t>(c, "cost"), cost_of(pair, p.disparities));
}

INSTANTIATE_TEST_SUITE_P(Sizes, SgmCostEquivalence, testing::ValuesIn(kSgmCases), sgm_case_name);

class SgmAggregateEquivalence : public testing::TestWithParam<SgmCase> {};

// 4 and 8 paths on each case; the message names the count.
TEST_P(SgmAggregateEquivalence, CostToSumBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  const SgmCase& p = GetParam();
  const auto cost = cost_of(random_pair(p.shape, p.disparities, p.seed), p.disparities);
  for (int paths : {4, 8}) {
    const SgmAggregateParams params{p.shape, p.disparities, 9, 110, paths};
    test::KernelCase c;
    c.kernel = "sgm_aggregate " + std::to_string(paths) + " paths";
    c.input("cost", cost).output("sum", sgm_sum_bytes(p.shape.pixels(), p.disparities), test::Element::kU16);
    c.record = [params](Backend& b, test::KernelBuffers& buf, int) { b.sgm_aggregate(buf.in("cost"), buf.out("sum"), params); };
    const test::Equivalence e = test::expect_equivalent(*vulkan, c);
    EXPECT_EQ(e.cpu.get<uint16_t>(c, "sum"), sum_of(cost, params)) << paths << " paths";
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, SgmAggregateEquivalence, testing::ValuesIn(kSgmCases), sgm_case_name);

class SgmSelectEquivalence : public testing::TestWithParam<SgmCase> {};

// Both maps, then the left map alone (no right buffer): the same left map either way.
TEST_P(SgmSelectEquivalence, SumToMapsBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  const SgmCase& p = GetParam();
  const auto cost = cost_of(random_pair(p.shape, p.disparities, p.seed), p.disparities);
  const auto sum = sum_of(cost, {p.shape, p.disparities, 30, 100, 8});
  const SgmSelectParams params{p.shape, p.disparities, 10};
  const size_t map_bytes = disparity_bytes(p.shape.pixels());
  test::KernelCase both;
  both.kernel = "sgm_select, both maps";
  both.input("sum", sum).output("left", map_bytes, test::Element::kU16).output("right", map_bytes, test::Element::kU16);
  both.record = [params](Backend& b, test::KernelBuffers& buf, int) {
    b.sgm_select(buf.in("sum"), buf.out("left"), &buf.out("right"), params);
  };
  const test::Equivalence with_right = test::expect_equivalent(*vulkan, both);
  test::KernelCase left_only;
  left_only.kernel = "sgm_select, left map alone";
  left_only.input("sum", sum).output("left", map_bytes, test::Element::kU16);
  left_only.record = [params](Backend& b, test::KernelBuffers& buf, int) {
    b.sgm_select(buf.in("sum"), buf.out("left"), nullptr, params);
  };
  const test::Equivalence alone = test::expect_equivalent(*vulkan, left_only);
  EXPECT_EQ(alone.cpu.get<uint16_t>(left_only, "left"), with_right.cpu.get<uint16_t>(both, "left"));
}

INSTANTIATE_TEST_SUITE_P(Sizes, SgmSelectEquivalence, testing::ValuesIn(kSgmCases), sgm_case_name);

// Images to both maps in one frame: census, cost, aggregation, selection, with every
// intermediate volume compared too.
test::KernelCase pipeline_case(const StereoPair& pair, const SgmAggregateParams& p, int uniqueness) {
  const ImageShape s = pair.left.shape;
  const size_t n = s.pixels();
  test::KernelCase c;
  c.kernel = "census_transform + sgm_cost + sgm_aggregate (" + std::to_string(p.paths) + " paths) + sgm_select";
  c.input("left image", pair.left.pixels, gray_bytes(n))
      .input("right image", pair.right.pixels, gray_bytes(n))
      .output("census left", census_bytes(n), test::Element::kU32)
      .output("census right", census_bytes(n), test::Element::kU32)
      .output("cost", sgm_cost_bytes(n, p.disparities), test::Element::kU8)
      .output("sum", sgm_sum_bytes(n, p.disparities), test::Element::kU16)
      .output("left", disparity_bytes(n), test::Element::kU16)
      .output("right", disparity_bytes(n), test::Element::kU16);
  c.record = [p, s, uniqueness](Backend& b, test::KernelBuffers& buf, int) {
    b.census_transform(buf.in("left image"), buf.out("census left"), s);
    b.census_transform(buf.in("right image"), buf.out("census right"), s);
    b.sgm_cost(buf.out("census left"), buf.out("census right"), buf.out("cost"), {s, p.disparities});
    b.sgm_aggregate(buf.out("cost"), buf.out("sum"), p);
    b.sgm_select(buf.out("sum"), buf.out("left"), &buf.out("right"), {s, p.disparities, uniqueness});
  };
  return c;
}

class SgmPipelineEquivalence : public testing::TestWithParam<SgmCase> {};

TEST_P(SgmPipelineEquivalence, RandomPairsBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  const SgmCase& p = GetParam();
  const StereoPair pair = random_pair(p.shape, p.disparities, p.seed);
  for (int paths : {4, 8}) test::expect_equivalent(*vulkan, pipeline_case(pair, {p.shape, p.disparities, 9, 110, paths}, 10));
}

INSTANTIATE_TEST_SUITE_P(Sizes, SgmPipelineEquivalence, testing::ValuesIn(kSgmCases), sgm_case_name);

TEST(SgmPipelineEquivalenceReal, MiddleburyTsukubaMatcherBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  VKP_REQUIRE_DATA(left_path, "middlebury/tsukuba/scene1.row3.col3.ppm");
  VKP_REQUIRE_DATA(right_path, "middlebury/tsukuba/scene1.row3.col4.ppm");
  const StereoPair pair = read_stereo_pair(left_path.string(), right_path.string());
  SgmParams p;
  p.disparities = 16;
  for (const bool checks : {false, true}) {  // the defaults, then with uniqueness and the left-right check
    p.uniqueness = checks ? 10 : 0;
    p.lr_check = checks;
    const DisparityMap want = compute_sgm(test::cpu_backend(), pair.left, pair.right, p);
    const DisparityMap got = compute_sgm(*vulkan, pair.left, pair.right, p);
    EXPECT_EQ(got.values, want.values) << "checks " << checks;
    // Not a degenerate map: most pixels matched.
    const auto matched = std::count_if(want.values.begin(), want.values.end(), [](uint16_t v) { return v != 0; });
    EXPECT_GT(matched, static_cast<long>(want.values.size() * 7 / 10)) << "checks " << checks;
  }
}

}  // namespace
}  // namespace vkp
