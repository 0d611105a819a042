// Semi-global matching: the CPU kernels against the recurrence written out directly, the
// shaders against the CPU bit for bit (cost, sum, both maps), and the matcher on a real pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <random>
#include <vector>

#include "engine/kernels/backend.h"
#include "engine/core/error.h"
#include "engine/kernels/census.h"
#include "engine/stereo/sgm_matcher.h"
#include "engine/stereo/stereo_image.h"
#include "equivalence_support.h"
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

// Every stage's output on one backend, in guarded buffers.
struct SgmRun {
  std::vector<uint8_t> cost;
  std::vector<uint16_t> sum, left, right;
  bool guards_intact = false;
};

SgmRun run_kernels(Backend& b, const StereoPair& pair, const SgmAggregateParams& p, int uniqueness) {
  const ImageShape s = pair.left.shape;
  const size_t n = s.pixels();
  std::unique_ptr<Buffer> image[2], census[2];
  const GrayImage* views[2] = {&pair.left, &pair.right};
  for (int v = 0; v < 2; ++v) {
    image[v] = b.create_buffer(gray_bytes(n));
    census[v] = b.create_buffer(census_bytes(n));
    b.upload(*image[v], views[v]->pixels.data(), n);
  }
  test::GuardedBuffer cost(b, sgm_cost_bytes(n, p.disparities)), sum(b, sgm_sum_bytes(n, p.disparities)),
      left(b, disparity_bytes(n)), right(b, disparity_bytes(n));
  for (auto* g : {&cost, &sum, &left, &right}) g->fill_payload(0xa5a5a5a5u);
  Frame recording = b.begin_frame();
  for (int v = 0; v < 2; ++v) b.census_transform(*image[v], *census[v], s);
  b.sgm_cost(*census[0], *census[1], cost.buffer(), {s, p.disparities});
  b.sgm_aggregate(cost.buffer(), sum.buffer(), p);
  b.sgm_select(sum.buffer(), left.buffer(), &right.buffer(), {s, p.disparities, uniqueness});
  recording.submit();
  SgmRun run{cost.download<uint8_t>(), sum.download<uint16_t>(), left.download<uint16_t>(), right.download<uint16_t>()};
  run.guards_intact = cost.guard_intact() && sum.guard_intact() && left.guard_intact() && right.guard_intact();
  return run;
}

TEST(SgmEquivalence, RandomPairsBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  const struct {
    ImageShape shape;
    int D;
  } cases[] = {{{1, 1}, 4}, {{5, 3}, 8}, {{37, 21}, 16}, {{64, 48}, 32}};
  uint64_t seed = 40;
  for (const auto& c : cases) {
    const StereoPair pair = random_pair(c.shape, c.D, seed++);
    for (int paths : {4, 8}) {
      const SgmAggregateParams p{c.shape, c.D, 9, 110, paths};
      const SgmRun want = run_kernels(test::cpu_backend(), pair, p, 10);
      const SgmRun got = run_kernels(*vulkan, pair, p, 10);
      const std::string what = std::to_string(c.shape.width) + "x" + std::to_string(c.shape.height) + " D " +
                               std::to_string(c.D) + " paths " + std::to_string(paths);
      EXPECT_TRUE(want.guards_intact && got.guards_intact) << what;
      EXPECT_EQ(got.cost, want.cost) << what;
      EXPECT_EQ(got.sum, want.sum) << what;
      EXPECT_EQ(got.left, want.left) << what;
      EXPECT_EQ(got.right, want.right) << what;
    }
  }
}

TEST(SgmEquivalence, LeftMapAloneIsTheSame) {
  VKP_REQUIRE_VULKAN(vulkan);
  const ImageShape s{33, 17};
  const StereoPair pair = random_pair(s, 16, 90);
  const SgmAggregateParams p{s, 16, 30, 100, 8};
  const SgmRun both = run_kernels(test::cpu_backend(), pair, p, 10);
  for (Backend* b : {&test::cpu_backend(), vulkan}) {
    const SgmRun run = run_kernels(*b, pair, p, 10);  // for the sums
    auto sum = b->create_buffer(sgm_sum_bytes(s.pixels(), 16));
    test::GuardedBuffer left(*b, disparity_bytes(s.pixels()));
    b->upload(*sum, run.sum.data(), sgm_sum_bytes(s.pixels(), 16));
    Frame recording = b->begin_frame();
    b->sgm_select(*sum, left.buffer(), nullptr, {s, 16, 10});
    recording.submit();
    EXPECT_EQ(left.download<uint16_t>(), both.left) << b->device().name;
    EXPECT_TRUE(left.guard_intact()) << b->device().name;
  }
}

TEST(SgmEquivalence, MiddleburyTsukubaMatcherBitForBit) {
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
