// BackgroundModel (engine/background/): shadow suppression on synthetic shadows, selective
// update, learning from background images, blob removal, both backends alike, one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "engine/background/background_model.h"
#include "engine/background/blob_filter.h"
#include "engine/core/error.h"
#include "sim/background_views.h"
#include "test_support.h"

namespace vkp {
namespace {

// A textured background: sums of oriented sines, coarse and fine (the fine one gives the 3x3
// neighbourhoods the texture the grey shadow test relies on, as the simulator's fractal
// textures do), about 40..210.
cv::Mat textured_background(int w, int h, int channels, uint64_t seed, double fine = 12) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  cv::Mat m(h, w, CV_8UC(channels));
  double f[3][4];
  for (auto& c : f)
    for (auto& v : c) v = u(rng);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        const double v = 125 + 35 * std::sin(0.31 * x * (0.5 + f[c][0]) + 0.17 * y * f[c][1]) +
                         30 * std::sin(0.23 * y * (0.5 + f[c][2]) - 0.11 * x * f[c][3]) +
                         fine * std::sin(1.7 * x) * std::sin(1.3 * y) + (c - 1) * 15;
        m.ptr<uint8_t>(y)[x * channels + c] = cv::saturate_cast<uint8_t>(v);
      }
  return m;
}

// The background with fresh noise (sigma 2, as the simulator), a cast shadow (every channel
// times `shadow_ratio`: brightness down, chromaticity and texture kept) over `shadow`, and a
// "person" (a bright, differently textured patch) over `person`.
cv::Mat frame_over(const cv::Mat& bg, const cv::Rect& shadow, double shadow_ratio, const cv::Rect& person,
                   uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 2);
  cv::Mat f = bg.clone();
  const int C = bg.channels();
  for (int y = 0; y < f.rows; ++y)
    for (int x = 0; x < f.cols; ++x)
      for (int c = 0; c < C; ++c) {
        double v = bg.ptr<uint8_t>(y)[x * C + c];
        if (shadow.contains({x, y})) v *= shadow_ratio;
        if (person.contains({x, y})) v = 200 + 30 * std::sin(0.9 * x) * std::cos(0.7 * y) - 20 * c;
        f.ptr<uint8_t>(y)[x * C + c] = cv::saturate_cast<uint8_t>(v + noise(rng));
      }
  return f;
}

double fraction(const cv::Mat& m, const cv::Rect& r, uint8_t value) {
  return cv::countNonZero(m(r) == value) / static_cast<double>(r.area());
}

struct ShadowScene {
  cv::Mat bg, frame;
  cv::Rect shadow{20, 30, 60, 40}, person{110, 20, 30, 70};
};

ShadowScene shadow_scene(int channels, double ratio) {
  ShadowScene s;
  s.bg = textured_background(160, 120, channels, 7);
  s.frame = frame_over(s.bg, s.shadow, ratio, s.person, 8);
  return s;
}

BackgroundMasks run_once(Backend& b, const ShadowScene& s, const BackgroundParams& p = {}) {
  BackgroundModel model(b, {s.bg.cols, s.bg.rows}, s.bg.channels(), p);
  model.learn(s.bg);
  return model.apply(s.frame);
}

TEST(BackgroundModel, SyntheticShadowsAreSuppressedGreyAndColour) {
  for (int channels : {1, 3})
    for (double ratio : {0.5, 0.7, 0.85}) {
      SCOPED_TRACE("channels " + std::to_string(channels) + " ratio " + std::to_string(ratio));
      const ShadowScene s = shadow_scene(channels, ratio);
      const BackgroundMasks m = run_once(test::cpu_backend(), s);
      std::printf("[ shadow ] channels %d ratio %.2f: labelled shadow %.3f, foreground %.3f raw / %.3f cleaned; "
                  "person %.3f\n",
                  channels, ratio, fraction(m.labels, s.shadow, kLabelShadow),
                  fraction(m.labels, s.shadow, kLabelForeground), fraction(m.foreground, s.shadow, kLabelForeground),
                  fraction(m.foreground, s.person, kLabelForeground));
      // A light shadow (0.85) is partly within the threshold (background), the rest shadow.
      if (ratio < 0.8) {
        EXPECT_GT(fraction(m.labels, s.shadow, kLabelShadow), 0.8);
      }
      // Raw labels: pixel noise over the darkest shadowed texture breaks the ratio test here
      // and there (measured 8-11% grey, under 1% colour); cleaning removes those specks.
      EXPECT_LT(fraction(m.labels, s.shadow, kLabelForeground), channels == 1 ? 0.15 : 0.03);
      EXPECT_LT(fraction(m.foreground, s.shadow, kLabelForeground), 0.02);
      EXPECT_GT(fraction(m.foreground, s.person, kLabelForeground), 0.95);
      // Away from both, background.
      EXPECT_LT(fraction(m.foreground, {0, 100, 160, 20}, kLabelForeground), 0.01);
    }
}

TEST(BackgroundModel, WithoutShadowSuppressionTheShadowIsForeground) {
  // The same scene with the ratio test disabled: the shadow comes out as foreground, so the
  // previous test measures the suppression, not an easy scene.
  BackgroundParams p;
  p.shadow_lo = p.shadow_hi = 0.0;
  const ShadowScene s = shadow_scene(1, 0.6);
  const BackgroundMasks m = run_once(test::cpu_backend(), s, p);
  EXPECT_GT(fraction(m.foreground, s.shadow, kLabelForeground), 0.9);
}

TEST(BackgroundModel, ADarkUntexturedPersonOverTextureIsNotAShadow) {
  // A uniformly darker, untextured patch: the ratio lies in the shadow range, but the 3x3 ratios
  // over a textured background no longer agree (texture lost), so it stays foreground. (Over an
  // untextured background nothing in a grey image tells the two apart: see the method page.)
  // The fine texture here has +-30 grey levels (about 25% contrast): with the default spread of
  // 0.15 the test needs roughly that much.
  ShadowScene s;
  s.bg = textured_background(160, 120, 1, 7, 30);
  s.frame = frame_over(s.bg, {}, 1.0, s.person, 8);
  const cv::Rect dark(60, 70, 30, 30);
  s.frame(dark).setTo(0.55 * cv::mean(s.bg(dark))[0]);  // on average as dark as a 0.55 shadow
  const BackgroundMasks m = run_once(test::cpu_backend(), s);
  std::printf("[ shadow ] dark untextured patch: foreground %.3f cleaned, labelled shadow %.3f\n",
              fraction(m.foreground, dark, kLabelForeground), fraction(m.labels, dark, kLabelShadow));
  // Measured: 0.88 foreground, under 2% labelled shadow; the rest is where the flat patch
  // happens to match the background's own brightness within the threshold.
  EXPECT_GT(fraction(m.foreground, dark, kLabelForeground), 0.8);
  EXPECT_LT(fraction(m.labels, dark, kLabelShadow), 0.05);
}

TEST(BackgroundModel, BothBackendsGiveIdenticalMasksAndState) {
  VKP_REQUIRE_VULKAN(vk);
  for (int channels : {1, 3}) {
    const ShadowScene s = shadow_scene(channels, 0.7);
    BackgroundModel a(test::cpu_backend(), {160, 120}, channels), b(*vk, {160, 120}, channels);
    a.learn(s.bg);
    b.learn(s.bg);
    a.learn(s.frame);  // a second "background" image: the running average on both backends
    b.learn(s.frame);
    for (int k = 0; k < 3; ++k) {
      const cv::Mat f = frame_over(s.bg, s.shadow, 0.7, s.person + cv::Point(-10 * k, 5 * k), 20 + k);
      const BackgroundMasks ma = a.apply(f), mb = b.apply(f);
      EXPECT_EQ(cv::countNonZero(ma.labels != mb.labels), 0) << "frame " << k;
      EXPECT_EQ(cv::countNonZero(ma.foreground != mb.foreground), 0) << "frame " << k;
    }
    EXPECT_EQ(a.state(), b.state());
  }
}

TEST(BackgroundModel, SelectiveUpdateKeepsAStandingPersonForeground) {
  // A person stands still for 60 frames. Learning at the background rate everywhere absorbs
  // them; the slow foreground rate keeps them.
  const ShadowScene s = shadow_scene(1, 1.0);
  auto still_after = [&](double foreground_rate) {
    BackgroundParams p;
    p.learning_rate = 0.05;
    p.foreground_rate = foreground_rate;
    BackgroundModel m(test::cpu_backend(), {160, 120}, 1, p);
    m.learn(s.bg);
    BackgroundMasks last;
    for (int k = 0; k < 60; ++k) last = m.apply(frame_over(s.bg, {}, 1.0, s.person, 100 + k));
    return fraction(last.foreground, s.person, kLabelForeground);
  };
  EXPECT_GT(still_after(0.0), 0.95);
  EXPECT_LT(still_after(0.05), 0.3);
}

TEST(BackgroundModel, LearnsAnAverageOfBackgroundImages) {
  // Two images: the mean is their average (first sets it, the second comes in at rate 1/2).
  cv::Mat a(4, 4, CV_8UC1, cv::Scalar(100)), b(4, 4, CV_8UC1, cv::Scalar(120));
  BackgroundModel m(test::cpu_backend(), {4, 4}, 1);
  EXPECT_FALSE(m.started());
  m.learn(a);
  m.learn(b);
  const auto state = m.state();
  for (size_t i = 0; i < 16; ++i) EXPECT_EQ(state[2 * i], 110u * 256) << i;
}

TEST(BackgroundModel, FirstApplyStartsTheModel) {
  const ShadowScene s = shadow_scene(1, 0.7);
  BackgroundModel m(test::cpu_backend(), {160, 120}, 1);
  const BackgroundMasks first = m.apply(s.bg);
  EXPECT_EQ(cv::countNonZero(first.labels), 0);
  EXPECT_TRUE(m.started());
  EXPECT_GT(fraction(m.apply(s.frame).foreground, s.person, kLabelForeground), 0.95);
}

TEST(BackgroundModel, SmallBlobsAreRemoved) {
  std::vector<uint8_t> mask(20 * 10, 0);
  auto set = [&](int x, int y) { mask[y * 20 + x] = kLabelForeground; };
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) set(x, y);  // 25 px
  set(10, 2);
  set(11, 3);  // 2 px, diagonal: one 8-connected blob
  set(19, 9);  // 1 px
  mask[15] = kLabelShadow;  // not foreground: untouched
  EXPECT_EQ(remove_small_blobs(mask, {20, 10}, 3), 1);
  EXPECT_EQ(std::count(mask.begin(), mask.end(), kLabelForeground), 25);
  EXPECT_EQ(mask[15], kLabelShadow);
  EXPECT_EQ(remove_small_blobs(mask, {20, 10}, 26), 0);
  EXPECT_EQ(std::count(mask.begin(), mask.end(), kLabelForeground), 0);
}

void expect_one_line_error(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    FAIL() << "no error; expected one containing " << part;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(part), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(BackgroundModel, BadInputGivesOneLineErrors) {
  Backend& b = test::cpu_backend();
  StereoBackground stereo(b, {8, 6});
  const cv::Mat ok(6, 8, CV_8UC1, cv::Scalar(50));
  expect_one_line_error([&] { stereo.learn(cv::Mat(), ok); }, "left view: empty image");
  expect_one_line_error([&] { stereo.learn(ok, cv::Mat(6, 9, CV_8UC1)); }, "right view: image is 9x6 but the model is 8x6");
  expect_one_line_error([&] { stereo.apply(ok, cv::Mat(6, 8, CV_8UC3)); }, "right view: image has 3 channels");
  expect_one_line_error([&] { stereo.apply(cv::Mat(6, 8, CV_16UC1), ok); }, "left view: images must be 8-bit");
  EXPECT_FALSE(b.in_frame());  // a refused frame leaves the backend usable
  stereo.learn(ok, ok);
  EXPECT_NO_THROW(stereo.apply(ok, ok));
  BackgroundParams p;
  p.k_sigma = 9;
  expect_one_line_error([&] { BackgroundModel(b, {8, 6}, 1, p); }, "k_sigma");
  expect_one_line_error([&] { BackgroundModel(b, {0, 6}, 1); }, "image size must be positive");
  expect_one_line_error([&] { BackgroundModel(b, {8, 6}, 2); }, "1 or 3 channels");
}

}  // namespace
}  // namespace vkp
