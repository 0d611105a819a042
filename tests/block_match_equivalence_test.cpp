// Block matching, its prefilter, the left-right check and disparity-to-depth: the fast CPU
// matcher against the plain reference, the shaders against the CPU bit for bit (random pairs of
// several sizes, both costs, both views, with and without a mask; the Tsukuba pair), and
// hand-made cases of each rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>

#include "engine/core/error.h"
#include "engine/stereo/block_matcher.h"
#include "engine/kernels/census.h"
#include "eval/disparity_metric.h"
#include "engine/stereo/stereo_depth.h"
#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "kernels_cpu/block_match.h"
#include "kernels_cpu/census_transform.h"
#include "kernels_cpu/stereo_prefilter.h"
#include "test_support.h"

namespace vkp {
namespace {

GrayImage random_mask(const ImageShape& s, uint64_t seed) {
  std::mt19937_64 rng(seed);
  GrayImage m{s, std::vector<uint8_t>(s.pixels(), 0)};
  // Two blobs (one touching the border) and scattered single pixels.
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const bool blob = (x - s.width / 3) * (x - s.width / 3) + (y - s.height / 2) * (y - s.height / 2) <
                            s.width * s.height / 12 ||
                        (x > s.width * 3 / 4 && y < s.height / 3);
      m.pixels[static_cast<size_t>(y) * s.width + x] = blob || (rng() % 17 == 0) ? static_cast<uint8_t>(1 + rng() % 255) : 0;
    }
  return m;
}

struct Views {
  std::vector<uint8_t> lg, rg;
  std::vector<uint32_t> lc, rc;
  cpu::MatchViews spans() const { return {lg, rg, lc, rc}; }
};

Views cpu_views(const StereoPair& p, int cap) {
  const ImageShape s = p.left.shape;
  Views v;
  v.lg.resize(gray_bytes(s.pixels()));
  v.rg.resize(gray_bytes(s.pixels()));
  std::vector<uint8_t> l(gray_bytes(s.pixels()), 0), r(gray_bytes(s.pixels()), 0);
  std::copy(p.left.pixels.begin(), p.left.pixels.end(), l.begin());
  std::copy(p.right.pixels.begin(), p.right.pixels.end(), r.begin());
  cpu::stereo_prefilter(l, s, cap, v.lg);
  cpu::stereo_prefilter(r, s, cap, v.rg);
  v.lc.resize(census_bytes(s.pixels()) / 4);
  v.rc.resize(census_bytes(s.pixels()) / 4);
  cpu::census_transform(l, s, v.lc);
  cpu::census_transform(r, s, v.rc);
  return v;
}

struct Case {
  int w, h;
  BlockMatchParams p;
  bool mask;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  const ImageShape sizes[] = {{1, 1}, {2, 3}, {7, 5}, {33, 17}, {70, 64}};
  int i = 0;
  for (const ImageShape& s : sizes)
    for (MatchCost cost : {MatchCost::Sad, MatchCost::Census})
      for (bool right : {false, true}) {
        BlockMatchParams p;
        p.shape = s;
        p.cost = cost;
        p.right_view = right;
        p.max_disparity = std::vector<int>{1, 7, 16, 24}[i % 4];
        p.block = std::vector<int>{3, 5, 9, 7, 11}[i % 5];
        p.uniqueness_percent = std::vector<int>{0, 5, 15}[i % 3];
        p.texture_threshold = cost == MatchCost::Sad ? std::vector<int>{0, 40, 200}[i % 3] : 0;
        p.prefilter_cap = std::vector<int>{31, 9, 1}[i % 3];
        p.subpixel = i % 4 != 3;
        out.push_back({s.width, s.height, p, i % 2 == 1});
        ++i;
      }
  return out;
}

std::vector<uint16_t> run_cpu(const Case& c, bool reference, uint64_t seed) {
  const StereoPair pair = test::random_stepped_pair(c.w, c.h, seed, c.p.max_disparity);
  const Views v = cpu_views(pair, c.p.prefilter_cap);
  const GrayImage m = random_mask(c.p.shape, seed + 1);
  std::vector<uint16_t> out(disparity_bytes(c.p.shape.pixels()) / 2, 0xABCD);
  const std::span<const uint8_t> mask = c.mask ? std::span<const uint8_t>(m.pixels) : std::span<const uint8_t>();
  if (reference)
    cpu::block_match_reference(v.spans(), mask, c.p, out);
  else
    cpu::block_match(v.spans(), mask, c.p, out);
  return out;
}

std::string describe(const Case& c) {
  return std::to_string(c.w) + "x" + std::to_string(c.h) + " " + to_string(c.p.cost) + " D=" +
         std::to_string(c.p.max_disparity) + " block=" + std::to_string(c.p.block) +
         (c.p.right_view ? " right" : " left") + (c.mask ? " masked" : "") +
         " u=" + std::to_string(c.p.uniqueness_percent) + " tex=" + std::to_string(c.p.texture_threshold);
}

// The views padded to whole words, as the kernels read them.
std::vector<uint8_t> padded(const std::vector<uint8_t>& pixels) {
  std::vector<uint8_t> v(gray_bytes(pixels.size()), 0);
  std::copy(pixels.begin(), pixels.end(), v.begin());
  return v;
}

// Both views prefiltered (Sad) or census-transformed (Census), then block_match, in one frame:
// the views are outputs too, compared as the map is.
test::KernelCase block_match_case(const StereoPair& pair, const GrayImage* mask, const BlockMatchParams& p) {
  const ImageShape s = p.shape;
  const size_t view_bytes = p.cost == MatchCost::Sad ? gray_bytes(s.pixels()) : census_bytes(s.pixels());
  const test::Element view = p.cost == MatchCost::Sad ? test::Element::kU8 : test::Element::kU32;
  test::KernelCase c;
  c.kernel = "block_match";
  c.input("left", padded(pair.left.pixels))
      .input("right", padded(pair.right.pixels))
      .input("mask", mask != nullptr ? padded(mask->pixels) : std::vector<uint8_t>(gray_bytes(s.pixels()), 0))
      .output("left view", view_bytes, view)
      .output("right view", view_bytes, view)
      .output("disparity", disparity_bytes(s.pixels()), test::Element::kU16);
  const bool masked = mask != nullptr;
  c.record = [p, s, masked](Backend& b, test::KernelBuffers& buf, int) {
    if (p.cost == MatchCost::Sad) {
      b.stereo_prefilter(buf.in("left"), buf.out("left view"), s, p.prefilter_cap);
      b.stereo_prefilter(buf.in("right"), buf.out("right view"), s, p.prefilter_cap);
    } else {
      b.census_transform(buf.in("left"), buf.out("left view"), s);
      b.census_transform(buf.in("right"), buf.out("right view"), s);
    }
    b.block_match(buf.out("left view"), buf.out("right view"), masked ? &buf.in("mask") : nullptr, buf.out("disparity"), p);
  };
  return c;
}

TEST(BlockMatch, FastMatcherEqualsTheReference) {
  for (const Case& c : cases()) EXPECT_EQ(run_cpu(c, false, 11), run_cpu(c, true, 11)) << describe(c);
}

TEST(BlockMatch, FindsTheShiftOfATexturedPair) {
  // A pure shift by 6 px: every pixel far enough from the left edge matches 6 (to the nearest
  // pixel: random texture makes the costs at 5 and 7 unequal, so the parabola moves a little).
  std::mt19937_64 rng(5);
  StereoPair p{{{60, 30}, std::vector<uint8_t>(1800)}, {{60, 30}, std::vector<uint8_t>(1800)}};
  for (auto& v : p.left.pixels) v = static_cast<uint8_t>(rng() % 256);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 60; ++x) p.right.pixels[y * 60 + x] = p.left.pixels[y * 60 + std::min(x + 6, 59)];
  for (MatchCost cost : {MatchCost::Sad, MatchCost::Census}) {
    BlockMatcher m(test::cpu_backend(), [&] {
      BlockMatchParams q = default_block_match_params({60, 30}, 16);
      q.cost = cost;
      return q;
    }(), false);
    const DisparityMap d = m.compute(p.left, p.right);
    for (int y = 0; y < 30; ++y)
      for (int x = 12; x < 50; ++x) ASSERT_EQ((d.at(x, y) + 8) / 16, 6) << to_string(cost) << " at " << x << "," << y;
  }
}

TEST(BlockMatch, PickDisparityRules) {
  BlockMatchParams p;
  p.uniqueness_percent = 10;
  const std::vector<uint16_t> clear = {50, 40, 20, 40, 60};
  EXPECT_EQ(cpu::pick_disparity(clear, 0, p), 2 * 16);  // symmetric: no offset
  const std::vector<uint16_t> skewed = {50, 30, 20, 40, 60};
  // a = 30 - 40 = -10, q = 2 * (70 - 40) = 60: o = -(320 + 60) / 120 = -3 (-2.67 rounded).
  EXPECT_EQ(cpu::pick_disparity(skewed, 0, p), 2 * 16 - 3);
  const std::vector<uint16_t> ambiguous = {21, 40, 20, 40, 60};  // 21 <= 20 * 1.1, 2 px away
  EXPECT_EQ(cpu::pick_disparity(ambiguous, 0, p), 0);
  p.uniqueness_percent = 0;
  EXPECT_EQ(cpu::pick_disparity(ambiguous, 0, p), 2 * 16);
  const std::vector<uint16_t> at_zero = {10, 40};
  EXPECT_EQ(cpu::pick_disparity(at_zero, 0, p), 1) << "a match at d = 0 is not 'no match'";
  p.texture_threshold = 5;
  EXPECT_EQ(cpu::pick_disparity(clear, 4, p), 0);
  EXPECT_EQ(cpu::pick_disparity(clear, 5, p), 2 * 16);
  p.texture_threshold = 0;
  p.subpixel = false;
  EXPECT_EQ(cpu::pick_disparity(skewed, 0, p), 2 * 16);
}

// A row of the table: one size and cost, whose left-view and right-view cases (each with its own
// disparity range, block, uniqueness, texture threshold, cap and mask) run in turn.
struct MatchRow {
  ImageShape shape;
  MatchCost cost;
};

std::string row_name(const MatchRow& r) {
  return std::to_string(r.shape.width) + "x" + std::to_string(r.shape.height) + "_" + to_string(r.cost);
}

void PrintTo(const MatchRow& r, std::ostream* os) { *os << row_name(r); }

std::vector<MatchRow> rows() {
  std::vector<MatchRow> out;
  for (const Case& c : cases())
    if (!c.p.right_view) out.push_back({c.p.shape, c.p.cost});
  return out;
}

class BlockMatchEquivalence : public testing::TestWithParam<MatchRow> {};

TEST_P(BlockMatchEquivalence, ShaderEqualsCpuOnRandomPairs) {
  VKP_REQUIRE_VULKAN(vk);
  for (const Case& c : cases()) {
    if (c.p.shape != GetParam().shape || c.p.cost != GetParam().cost) continue;
    const StereoPair pair = test::random_stepped_pair(c.w, c.h, 21, c.p.max_disparity);
    const GrayImage mask = random_mask(c.p.shape, 22);
    test::KernelCase k = block_match_case(pair, c.mask ? &mask : nullptr, c.p);
    k.kernel += " " + describe(c);
    test::expect_equivalent(*vk, k);
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BlockMatchEquivalence, testing::ValuesIn(rows()),
                         [](const testing::TestParamInfo<MatchRow>& p) { return row_name(p.param); });

TEST(BlockMatchEquivalenceReal, ShaderEqualsCpuOnTsukuba) {
  VKP_REQUIRE_DATA(file, "middlebury/tsukuba/scene1.row3.col3.ppm");
  VKP_REQUIRE_VULKAN(vk);
  const MiddleburyPair t = load_middlebury_pair(test::shared_data_dir().string(), "tsukuba");
  const GrayImage mask = random_mask(t.views.left.shape, 3);
  for (MatchCost cost : {MatchCost::Sad, MatchCost::Census}) {
    BlockMatchParams p = default_block_match_params(t.views.left.shape, t.max_disparity);
    p.cost = cost;
    const bool masked = cost == MatchCost::Census;
    test::KernelCase c = block_match_case(t.views, masked ? &mask : nullptr, p);
    c.kernel += std::string(" tsukuba ") + to_string(cost);
    test::expect_equivalent(*vk, c);
  }
}

TEST(BlockMatch, BadArgumentsAreOneLineErrors) {
  Backend& b = test::cpu_backend();
  auto small = b.create_buffer(8), img = b.create_buffer(gray_bytes(100)), out = b.create_buffer(disparity_bytes(100));
  BlockMatchParams p = default_block_match_params({10, 10}, 16);
  auto expect_error = [&](const std::function<void()>& f, const std::string& part) {
    Frame recording = b.begin_frame();
    try {
      f();
      ADD_FAILURE() << "accepted: " << part;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
    recording.submit();
  };
  BlockMatchParams q = p;
  q.block = 4;
  expect_error([&] { b.block_match(*img, *img, nullptr, *out, q); }, "block must be odd");
  q = p;
  q.max_disparity = 0;
  expect_error([&] { b.block_match(*img, *img, nullptr, *out, q); }, "max disparity");
  q = p;
  q.cost = MatchCost::Census;
  expect_error([&] { b.block_match(*img, *img, nullptr, *out, q); }, "block_match left");
  q.texture_threshold = 5;
  expect_error([&] { b.block_match(*img, *img, nullptr, *out, q); }, "texture");
  expect_error([&] { b.block_match(*img, *img, small.get(), *out, p); }, "block_match mask");
  expect_error([&] { b.stereo_prefilter(*img, *img, {10, 10}, 0); }, "cap");
  expect_error([&] { b.disparity_lr_check(*out, *out, *out, {10, 10}); }, "alias");
  expect_error([&] { b.disparity_to_depth(*out, *small, {{10, 10}, 1.0}); }, "disparity_to_depth depth");
  expect_error([&] { b.disparity_to_depth(*out, *img, {{10, 10}, 0.0}); }, "fx * baseline");
}

}  // namespace
}  // namespace vkp

namespace vkp {
namespace {

TEST(StereoDepth, DepthFrameFollowsTheRig) {
  StereoRig rig{PinholeCamera(Intrinsics{700, 700, 3.5, 1.5, 8, 3}), 0.12};
  DisparityMap d{{8, 3}, std::vector<uint16_t>(24, 0)};
  d.values[5] = 16 * 42;  // 42 px -> 700 * 0.12 / 42 = 2 m
  d.values[9] = 1;        // 1/16 px -> 1344 m
  const DepthFrame f = stereo_depth_frame(test::cpu_backend(), d, rig);
  EXPECT_FLOAT_EQ(f.depth_m[5], static_cast<float>(rig.depth_from_disparity(42.0)));
  EXPECT_FLOAT_EQ(f.depth_m[9], 1344.0f);
  EXPECT_EQ(f.depth_m[0], 0.0f);
  ASSERT_TRUE(f.camera.has_value());
  EXPECT_EQ(f.camera->width, 8);
  EXPECT_THROW(stereo_depth_frame(test::cpu_backend(), DisparityMap{{4, 3}, std::vector<uint16_t>(12)}, rig), Error);
}

}  // namespace
}  // namespace vkp
