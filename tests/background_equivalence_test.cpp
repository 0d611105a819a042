// Background model kernels: background_classify and background_update on the CPU reference and
// the shaders, bit for bit (labels and the fixed-point state), on random and real inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "engine/background/background_params.h"
#include "engine/kernels/backend.h"
#include "engine/core/error.h"
#include "equivalence_harness.h"
#include "kernels_cpu/background_classify.h"
#include "kernels_cpu/background_update.h"
#include "test_support.h"

namespace vkp {
namespace {

// A background, and a frame made of four kinds of regions over it: unchanged (with noise),
// shadowed (darkened by 0.5-0.85 with the texture kept), replaced (foreground) and extreme
// bytes (0, 255). The state is the background with small offsets and random variances, with a
// few pixels at the fixed-point extremes (mean 0 and 65280, var at its bounds).
struct Inputs {
  std::vector<uint8_t> image;
  std::vector<uint32_t> state;
  BackgroundKernelParams params;
};

Inputs random_inputs(int w, int h, int channels, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Inputs in;
  in.params = kernel_params(BackgroundParams{}, {w, h}, channels);
  const auto& p = in.params;
  const size_t values = static_cast<size_t>(w) * h * channels;
  std::uniform_int_distribution<int> byte(0, 255), noise(-4, 4), kind(0, 9);
  std::uniform_real_distribution<double> dark(0.5, 0.85);
  std::uniform_int_distribution<uint32_t> var(p.var_min_q8, p.var_max_q8), offset(0, 600);
  std::vector<uint8_t> bg(values);
  // Mostly backgrounds bright enough to hold shadows (>= 32), one pixel in 16 darker.
  std::uniform_int_distribution<int> bright(32, 255);
  for (size_t i = 0; i < values; ++i) bg[i] = static_cast<uint8_t>(i % 16 == 9 ? byte(rng) : bright(rng));
  in.image.assign(background_image_bytes(static_cast<size_t>(w) * h, channels), 0);
  // Regions are 8x8 blocks, so that the 3x3 neighbourhood of most shadow pixels is shadowed too;
  // shadows carry no noise, so their ratios agree to the rounding of the darkened bytes.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::mt19937_64 block(seed * 1000003 + static_cast<uint64_t>((y / 8) * 4096 + x / 8));
      const int k = kind(block);
      const double ratio = dark(block);
      for (int c = 0; c < channels; ++c) {
        const size_t i = (static_cast<size_t>(y) * w + x) * channels + c;
        int v = bg[i];
        if (k <= 3) v += noise(rng);
        else if (k <= 6) v = static_cast<int>(bg[i] * ratio);
        else if (k <= 8) v = byte(rng);
        else v = (x + y + c) % 2 ? 255 : 0;
        in.image[i] = static_cast<uint8_t>(std::clamp(v, 0, 255));
      }
    }
  in.state.resize(values * kBackgroundStateWords);
  for (size_t i = 0; i < values; ++i) {
    const int64_t m = (int64_t{bg[i]} << 8) + static_cast<int64_t>(offset(rng)) - 300;
    in.state[2 * i] = static_cast<uint32_t>(std::clamp<int64_t>(m, 0, 65280));
    in.state[2 * i + 1] = var(rng);
    if (i % 97 == 5) in.state[2 * i] = 0;
    if (i % 89 == 7) in.state[2 * i] = 65280;
    if (i % 83 == 3) in.state[2 * i + 1] = p.var_max_q8;
    if (i % 79 == 1) in.state[2 * i + 1] = p.var_min_q8;
  }
  return in;
}

struct BackgroundCase {
  int width, height, channels;
  uint64_t seed;
};

std::string case_name(const BackgroundCase& c) {
  return std::to_string(c.width) + "x" + std::to_string(c.height) + (c.channels == 1 ? "_grey" : "_colour") +
         "_seed" + std::to_string(c.seed);
}

void PrintTo(const BackgroundCase& c, std::ostream* os) { *os << case_name(c); }

// The sizes of the random suites: 1x1, single rows and columns, odd sizes, and one of whole words.
std::vector<BackgroundCase> background_cases() {
  std::vector<BackgroundCase> out;
  for (auto [w, h] : {std::pair{1, 1}, {3, 1}, {1, 5}, {7, 5}, {33, 17}, {64, 48}})
    out.push_back({w, h, 1, static_cast<uint64_t>(11 + w * h)});
  for (auto [w, h] : {std::pair{1, 1}, {5, 3}, {31, 19}, {64, 48}})
    out.push_back({w, h, 3, static_cast<uint64_t>(23 + w * h)});
  return out;
}

std::string background_case_name(const testing::TestParamInfo<BackgroundCase>& p) { return case_name(p.param); }

// classify alone: labels from a given state.
test::KernelCase classify_case(const Inputs& in) {
  const auto& p = in.params;
  test::KernelCase c;
  c.kernel = "background_classify";
  c.input("image", in.image).input("state", in.state).output("labels", gray_bytes(p.shape.pixels()), test::Element::kU8);
  c.record = [p](Backend& b, test::KernelBuffers& buf, int) {
    b.background_classify(buf.in("image"), buf.in("state"), p, buf.out("labels"));
  };
  return c;
}

// classify -> update, `frames` times over the same image (the state keeps learning), in one
// submission per frame: the last labels and the final state.
test::KernelCase learning_case(const Inputs& in, int frames) {
  const auto& p = in.params;
  test::KernelCase c;
  c.kernel = "background_classify + background_update, " + std::to_string(frames) + " frames";
  c.frames = frames;
  c.input("image", in.image)
      .in_place("state", in.state, test::Element::kU32)
      .output("labels", gray_bytes(p.shape.pixels()), test::Element::kU8);
  c.record = [p](Backend& b, test::KernelBuffers& buf, int) {
    b.background_classify(buf.in("image"), buf.out("state"), p, buf.out("labels"));
    b.background_update(buf.in("image"), buf.out("labels"), p, buf.out("state"));
  };
  return c;
}

class BackgroundClassifyEquivalence : public testing::TestWithParam<BackgroundCase> {};

TEST_P(BackgroundClassifyEquivalence, RandomInputsBitForBit) {
  VKP_REQUIRE_VULKAN(vk);
  const BackgroundCase& p = GetParam();
  test::expect_equivalent(*vk, classify_case(random_inputs(p.width, p.height, p.channels, p.seed)));
}

// Every size's labels are compared again after three frames of learning
// (BackgroundUpdateEquivalence), so classify alone needs only the size classes.
INSTANTIATE_TEST_SUITE_P(Sizes, BackgroundClassifyEquivalence,
                         testing::Values(BackgroundCase{1, 1, 1, 12}, BackgroundCase{33, 17, 1, 572},
                                         BackgroundCase{1, 1, 3, 24}, BackgroundCase{31, 19, 3, 612}),
                         background_case_name);

class BackgroundUpdateEquivalence : public testing::TestWithParam<BackgroundCase> {};

TEST_P(BackgroundUpdateEquivalence, ThreeLearningFramesBitForBit) {
  VKP_REQUIRE_VULKAN(vk);
  const BackgroundCase& p = GetParam();
  test::expect_equivalent(*vk, learning_case(random_inputs(p.width, p.height, p.channels, p.seed), 3));
}

INSTANTIATE_TEST_SUITE_P(Sizes, BackgroundUpdateEquivalence, testing::ValuesIn(background_cases()),
                         background_case_name);

TEST(BackgroundUpdateEquivalenceExtreme, ExtremeParameters) {
  // The largest k the overflow check allows, no floor, learning at the maximum rate 0.5, and a
  // shadow test that accepts any ratio: the fixed-point products at their bounds.
  VKP_REQUIRE_VULKAN(vk);
  Inputs in = random_inputs(29, 23, 1, 77);
  auto& p = in.params;
  p.k2_q8 = static_cast<uint32_t>(0xffffffffu / p.var_max_q8);
  p.floor2_q8 = 0;
  p.alpha_bg_q12 = 2048;
  p.alpha_fg_q12 = 2048;
  p.shadow_lo_q8 = 0;
  p.shadow_hi_q8 = 0xffffffffu;
  p.shadow_spread_q8 = 0xffffffffu;
  test::expect_equivalent(*vk, learning_case(in, 4));
  p.k2_q8 = 0;  // every changed pixel is outside
  p.alpha_fg_q12 = 0;
  test::expect_equivalent(*vk, learning_case(in, 2));
}

TEST(BackgroundKernels, RandomInputsHitEveryLabel) {
  // The random inputs are only a test if they reach all three outcomes, on both input kinds.
  for (int channels : {1, 3}) {
    const Inputs in = random_inputs(64, 48, channels, 5);
    std::vector<uint8_t> labels(gray_bytes(64 * 48));
    cpu::background_classify(in.image, in.state, in.params, labels);
    for (uint8_t want : {kLabelBackground, kLabelShadow, kLabelForeground}) {
      const auto n = std::count(labels.begin(), labels.begin() + 64 * 48, want);
      EXPECT_GT(n, 64 * 48 / 40) << "channels " << channels << " label " << int(want);
    }
  }
}

TEST(BackgroundKernels, UpdateMovesTowardsTheImageAndKeepsVarianceBounds) {
  // Reference semantics: with alpha = 0.5 the mean halves its distance to the image each frame
  // and the variance stays within [var_min, var_max].
  Inputs in = random_inputs(16, 8, 1, 3);
  in.params.alpha_bg_q12 = in.params.alpha_fg_q12 = 2048;
  std::vector<uint8_t> labels(gray_bytes(128), 0);
  std::vector<uint32_t> before = in.state, state = in.state;
  cpu::background_update(in.image, labels, in.params, state);
  for (size_t i = 0; i < 128; ++i) {
    const int64_t target = int64_t{in.image[i]} << 8;
    EXPECT_LE(std::abs(int64_t{state[2 * i]} - target), std::abs(int64_t{before[2 * i]} - target) / 2 + 1);
    EXPECT_GE(state[2 * i + 1], in.params.var_min_q8);
    EXPECT_LE(state[2 * i + 1], in.params.var_max_q8);
  }
}

// Tsukuba's view 3 as the background and view 4 (the camera moved: everything shifts by its
// disparity) as the frame, grey and colour: real texture, real edges. Empty when the data is absent.
std::optional<Inputs> middlebury_inputs(int channels) {
  const auto bg_path = test::shared_data_file("middlebury/tsukuba/scene1.row3.col3.ppm");
  const auto frame_path = test::shared_data_file("middlebury/tsukuba/scene1.row3.col4.ppm");
  if (bg_path.empty() || frame_path.empty()) return std::nullopt;
  const int mode = channels == 1 ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR;
  const cv::Mat bg = cv::imread(bg_path.string(), mode), frame = cv::imread(frame_path.string(), mode);
  require(!bg.empty() && !frame.empty(), bg_path.string() + ": not readable");
  Inputs in;
  in.params = kernel_params(BackgroundParams{}, {bg.cols, bg.rows}, channels);
  const size_t values = bg.total() * channels;
  in.image.assign(background_image_bytes(bg.total(), channels), 0);
  std::copy(frame.data, frame.data + values, in.image.begin());
  in.state.resize(values * kBackgroundStateWords);
  cpu::background_initial_state({bg.data, values}, values, 16 * 256, in.state);
  return in;
}

std::string channels_name(const testing::TestParamInfo<int>& p) { return p.param == 1 ? "grey" : "colour"; }

class BackgroundClassifyEquivalenceReal : public testing::TestWithParam<int> {};  // channels

TEST_P(BackgroundClassifyEquivalenceReal, MiddleburyViewsBitForBit) {
  VKP_REQUIRE_DATA(background, "middlebury/tsukuba/scene1.row3.col3.ppm");
  VKP_REQUIRE_DATA(frame, "middlebury/tsukuba/scene1.row3.col4.ppm");
  VKP_REQUIRE_VULKAN(vk);
  test::expect_equivalent(*vk, classify_case(*middlebury_inputs(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Channels, BackgroundClassifyEquivalenceReal, testing::Values(1, 3), channels_name);

class BackgroundUpdateEquivalenceReal : public testing::TestWithParam<int> {};  // channels

TEST_P(BackgroundUpdateEquivalenceReal, MiddleburyViewsTwoFramesBitForBit) {
  VKP_REQUIRE_DATA(background, "middlebury/tsukuba/scene1.row3.col3.ppm");
  VKP_REQUIRE_DATA(frame, "middlebury/tsukuba/scene1.row3.col4.ppm");
  VKP_REQUIRE_VULKAN(vk);
  test::expect_equivalent(*vk, learning_case(*middlebury_inputs(GetParam()), 2));
}

INSTANTIATE_TEST_SUITE_P(Channels, BackgroundUpdateEquivalenceReal, testing::Values(1, 3), channels_name);

TEST(BackgroundKernels, RejectsBadArguments) {
  Backend& b = test::cpu_backend();
  const BackgroundKernelParams p = kernel_params(BackgroundParams{}, {8, 8}, 1);
  auto image = b.create_buffer(64), state = b.create_buffer(background_state_bytes(64, 1)),
       labels = b.create_buffer(64), small = b.create_buffer(60);
  EXPECT_THROW(b.background_classify(*image, *state, p, *labels), Error);  // outside a frame
  Frame recording = b.begin_frame();
  EXPECT_THROW(b.background_classify(*small, *state, p, *labels), Error);
  EXPECT_THROW(b.background_classify(*image, *small, p, *labels), Error);
  EXPECT_THROW(b.background_update(*image, *small, p, *state), Error);
  BackgroundKernelParams bad = p;
  bad.channels = 2;
  EXPECT_THROW(b.background_classify(*image, *state, bad, *labels), Error);
  bad = p;
  bad.k2_q8 = 0xffffffffu;
  EXPECT_THROW(b.background_classify(*image, *state, bad, *labels), Error);
  bad = p;
  bad.alpha_bg_q12 = 4096;
  EXPECT_THROW(b.background_update(*image, *labels, bad, *state), Error);
  bad = p;
  bad.shape = {0, 8};
  EXPECT_THROW(b.background_classify(*image, *state, bad, *labels), Error);
  recording.submit();
}

}  // namespace
}  // namespace vkp
