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
#include "equivalence_support.h"
#include "kernels_cpu/block_match.h"
#include "kernels_cpu/census_transform.h"
#include "kernels_cpu/disparity_lr_check.h"
#include "kernels_cpu/disparity_to_depth.h"
#include "kernels_cpu/stereo_prefilter.h"
#include "test_support.h"

namespace vkp {
namespace {

// A textured left view and a right view shifted by a disparity that steps across the image,
// with noise and a few saturated pixels: matches exist, ties and flat patches happen.
StereoPair random_pair(int w, int h, uint64_t seed, int max_shift) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> level(0, 255), noise(-3, 3), coin(0, 40);
  StereoPair p{{{w, h}, std::vector<uint8_t>(static_cast<size_t>(w) * h)}, {{w, h}, {}}};
  for (auto& v : p.left.pixels) v = static_cast<uint8_t>(coin(rng) == 0 ? 255 * (level(rng) & 1) : level(rng) / 4 * 4);
  // Flat patch: ties everywhere in it.
  for (int y = 0; y < h / 3; ++y)
    for (int x = 0; x < w / 4; ++x) p.left.pixels[static_cast<size_t>(y) * w + x] = 90;
  p.right.pixels.resize(p.left.pixels.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int d = max_shift * (x * 3 / std::max(w, 1)) / 3;
      const int xs = std::min(x + d, w - 1);
      p.right.pixels[static_cast<size_t>(y) * w + x] =
          static_cast<uint8_t>(std::clamp(p.left.pixels[static_cast<size_t>(y) * w + xs] + noise(rng), 0, 255));
    }
  return p;
}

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
  const StereoPair pair = random_pair(c.w, c.h, seed, c.p.max_disparity);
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

// One backend's map for a case: views uploaded, prefilter or census, block_match into a guarded buffer.
std::vector<uint16_t> run_backend(Backend& b, const StereoPair& pair, const GrayImage* mask, const BlockMatchParams& p,
                                  bool* guards) {
  const ImageShape s = p.shape;
  auto pad = [&](const std::vector<uint8_t>& px) {
    std::vector<uint8_t> v(gray_bytes(s.pixels()), 0);
    std::copy(px.begin(), px.end(), v.begin());
    return v;
  };
  const size_t view_bytes = p.cost == MatchCost::Sad ? gray_bytes(s.pixels()) : census_bytes(s.pixels());
  auto l = b.create_buffer(gray_bytes(s.pixels())), r = b.create_buffer(gray_bytes(s.pixels()));
  auto m = b.create_buffer(gray_bytes(s.pixels()));
  test::GuardedBuffer lv(b, view_bytes), rv(b, view_bytes), out(b, disparity_bytes(s.pixels()));
  out.fill_payload(0x12345678u);
  b.upload(*l, pad(pair.left.pixels).data(), gray_bytes(s.pixels()));
  b.upload(*r, pad(pair.right.pixels).data(), gray_bytes(s.pixels()));
  if (mask != nullptr) b.upload(*m, pad(mask->pixels).data(), gray_bytes(s.pixels()));
  Frame recording = b.begin_frame();
  if (p.cost == MatchCost::Sad) {
    b.stereo_prefilter(*l, lv.buffer(), s, p.prefilter_cap);
    b.stereo_prefilter(*r, rv.buffer(), s, p.prefilter_cap);
  } else {
    b.census_transform(*l, lv.buffer(), s);
    b.census_transform(*r, rv.buffer(), s);
  }
  b.block_match(lv.buffer(), rv.buffer(), mask != nullptr ? m.get() : nullptr, out.buffer(), p);
  recording.submit();
  *guards = lv.guard_intact() && rv.guard_intact() && out.guard_intact();
  return out.download<uint16_t>();
}

TEST(BlockMatchEquivalence, ShaderEqualsCpuOnRandomPairs) {
  VKP_REQUIRE_VULKAN(vk);
  for (const Case& c : cases()) {
    const StereoPair pair = random_pair(c.w, c.h, 21, c.p.max_disparity);
    const GrayImage mask = random_mask(c.p.shape, 22);
    bool cpu_guard = false, vk_guard = false;
    const auto want = run_backend(test::cpu_backend(), pair, c.mask ? &mask : nullptr, c.p, &cpu_guard);
    const auto got = run_backend(*vk, pair, c.mask ? &mask : nullptr, c.p, &vk_guard);
    EXPECT_EQ(got, want) << describe(c);
    EXPECT_TRUE(cpu_guard && vk_guard) << describe(c) << ": a kernel wrote past its output";
  }
}

TEST(BlockMatchEquivalence, ShaderEqualsCpuOnTsukuba) {
  VKP_REQUIRE_DATA(file, "middlebury/tsukuba/scene1.row3.col3.ppm");
  VKP_REQUIRE_VULKAN(vk);
  const MiddleburyPair t = load_middlebury_pair(test::shared_data_dir().string(), "tsukuba");
  const GrayImage mask = random_mask(t.views.left.shape, 3);
  for (MatchCost cost : {MatchCost::Sad, MatchCost::Census}) {
    BlockMatchParams p = default_block_match_params(t.views.left.shape, t.max_disparity);
    p.cost = cost;
    bool g1 = false, g2 = false;
    const bool masked = cost == MatchCost::Census;
    const auto want = run_backend(test::cpu_backend(), t.views, masked ? &mask : nullptr, p, &g1);
    const auto got = run_backend(*vk, t.views, masked ? &mask : nullptr, p, &g2);
    EXPECT_EQ(got, want) << to_string(cost);
    EXPECT_TRUE(g1 && g2);
  }
}

TEST(StereoPrefilterEquivalence, ShaderEqualsCpuAndTheSobelByHand) {
  // Hand case: a vertical step 0 | 100 gives Sx = 4 * 100 at the edge, capped.
  const ImageShape s{4, 3};
  std::vector<uint8_t> img = {0, 0, 100, 100, 0, 0, 100, 100, 0, 0, 100, 100}, f(12);
  cpu::stereo_prefilter(img, s, 31, f);
  EXPECT_EQ(f[1], 62);  // clamp(400) + 31
  EXPECT_EQ(f[0], 31);  // clamped x-1 = x: Sx = 0
  EXPECT_EQ(f[3], 31);
  VKP_REQUIRE_VULKAN(vk);
  for (const ImageShape sh : {ImageShape{1, 1}, ImageShape{5, 3}, ImageShape{67, 31}}) {
    for (int cap : {1, 15, 31}) {
      const StereoPair pair = random_pair(sh.width, sh.height, 7, 4);
      std::vector<uint8_t> results[2];
      int i = 0;
      for (Backend* b : {&test::cpu_backend(), vk}) {
        auto in = b->create_buffer(gray_bytes(sh.pixels()));
        std::vector<uint8_t> padded(gray_bytes(sh.pixels()), 0);
        std::copy(pair.left.pixels.begin(), pair.left.pixels.end(), padded.begin());
        b->upload(*in, padded.data(), padded.size());
        test::GuardedBuffer out(*b, gray_bytes(sh.pixels()));
        out.fill_payload(0x77777777u);
        Frame recording = b->begin_frame();
        b->stereo_prefilter(*in, out.buffer(), sh, cap);
        recording.submit();
        EXPECT_TRUE(out.guard_intact());
        results[i++] = out.download<uint8_t>();
      }
      EXPECT_EQ(results[1], results[0]) << sh.width << "x" << sh.height << " cap " << cap;
    }
  }
}

std::vector<uint16_t> random_map(const ImageShape& s, int max16, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<uint16_t> m(disparity_bytes(s.pixels()) / 2, 0);
  for (size_t i = 0; i < s.pixels(); ++i) m[i] = rng() % 5 == 0 ? 0 : static_cast<uint16_t>(rng() % (max16 + 1));
  return m;
}

TEST(DisparityLrCheck, KeepsOnlyMatchesThatComeBack) {
  const ImageShape s{8, 1};
  //                      x: 0   1   2   3    4   5   6    7
  std::vector<uint16_t> left = {16, 40, 0, 32, 40, 41, 120, 47};
  std::vector<uint16_t> right = {30, 0, 24, 40, 58, 40, 0, 0};
  std::vector<uint16_t> out(8, 9);
  cpu::disparity_lr_check(left, right, s, 16, out);
  // x0: xr = -1 -> 0. x1: v = 40 -> xr = 1 - 3 = -2 -> 0. x2: no match. x3: xr = 1, r = 0 -> 0.
  // x4: xr = 4 - 3 = 1 -> r = 0 -> 0. x5: (41 + 8) / 16 = 3, xr = 2, r = 24, |41 - 24| = 17 > 16 -> 0.
  // x6: xr = 6 - 8 < 0 -> 0. x7: (47 + 8) / 16 = 3, xr = 4, r = 58, |47 - 58| = 11 -> kept.
  EXPECT_EQ(out, (std::vector<uint16_t>{0, 0, 0, 0, 0, 0, 0, 47}));
}

TEST(DisparityLrCheckEquivalence, ShaderEqualsCpu) {
  VKP_REQUIRE_VULKAN(vk);
  for (const ImageShape s : {ImageShape{1, 1}, ImageShape{3, 3}, ImageShape{101, 37}}) {
    const auto left = random_map(s, 40 * 16, 1), right = random_map(s, 40 * 16, 2);
    std::vector<uint16_t> results[2];
    int i = 0;
    for (Backend* b : {&test::cpu_backend(), vk}) {
      auto l = b->create_buffer(disparity_bytes(s.pixels())), r = b->create_buffer(disparity_bytes(s.pixels()));
      b->upload(*l, left.data(), disparity_bytes(s.pixels()));
      b->upload(*r, right.data(), disparity_bytes(s.pixels()));
      test::GuardedBuffer out(*b, disparity_bytes(s.pixels()));
      out.fill_payload(0x31313131u);
      Frame recording = b->begin_frame();
      b->disparity_lr_check(*l, *r, out.buffer(), s, 24);
      recording.submit();
      EXPECT_TRUE(out.guard_intact());
      results[i++] = out.download<uint16_t>();
    }
    EXPECT_EQ(results[1], results[0]) << s.width << "x" << s.height;
  }
}

TEST(DisparityToDepthEquivalence, ShaderAgreesWithCpuWithinThreeUlp) {
  // A rig of fx = 700 px and a 0.12 m baseline; every disparity from 0 up in steps of 509/16 px.
  const ImageShape s{129, 3};
  std::vector<uint16_t> disp(disparity_bytes(s.pixels()) / 2, 0);
  for (size_t i = 0; i < s.pixels(); ++i) disp[i] = static_cast<uint16_t>(i * 509 % 65536);
  const DisparityToDepthParams p{s, 700.0 * 0.12};
  std::vector<float> want(s.pixels());
  cpu::disparity_to_depth(disp, p, want);
  EXPECT_EQ(want[0], 0.0f);
  EXPECT_NEAR(want[1], 84.0 * 16 / 509, 1e-4);
  VKP_REQUIRE_VULKAN(vk);
  auto d = vk->create_buffer(disparity_bytes(s.pixels()));
  vk->upload(*d, disp.data(), disparity_bytes(s.pixels()));
  test::GuardedBuffer out(*vk, s.pixels() * sizeof(float));
  Frame recording = vk->begin_frame();
  vk->disparity_to_depth(*d, out.buffer(), p);
  recording.submit();
  EXPECT_TRUE(out.guard_intact());
  const auto got = out.download<float>();
  // Vulkan promises 2.5 ulp for a float divide; the multiply on the host is exact (x16).
  for (size_t i = 0; i < s.pixels(); ++i) {
    if (want[i] == 0) {
      EXPECT_EQ(got[i], 0.0f) << i;
      continue;
    }
    EXPECT_NEAR(got[i], want[i], 3.0f * (std::nextafter(want[i], INFINITY) - want[i])) << i;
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
