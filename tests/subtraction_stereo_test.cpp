// Subtraction stereo on simulated stereo sequences with people (seed 000's first step): the background
// model learns the person-free views, then block matching runs only on the left view's
// foreground. Measured against the simulator's truth: how much of each person gets a disparity,
// and the depth error there. Also: foreground-only matching is exactly full-frame matching
// restricted to the mask, and both backends agree. Figures print as "[ subtraction ] ..." and
// are quoted in docs/methods/stereo_block_matching.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "sim/background_views.h"
#include "sim/simulator.h"
#include "engine/kernels/block_matching.h"
#include "engine/stereo/subtraction_stereo.h"
#include "test_support.h"

namespace vkp {
namespace {

constexpr int kFrames = 4;
constexpr uint64_t kSeed = 11;  // not the seed the background defaults were tuned on (3)

struct Sequence {
  sim::Scenario scenario;
  sim::BackgroundViews empty;
  std::vector<sim::RenderedFrame> frames;
};

const Sequence& sequence(const std::string& name) {
  static std::map<std::string, Sequence> cache;  // rendered once per test run
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Sequence s{sim::make_scenario(name, kSeed, kFrames), {}, {}};
  s.empty = sim::render_background_views(s.scenario);
  for (int k = 0; k < kFrames; ++k) s.frames.push_back(sim::render_frame(s.scenario, k));
  return cache.emplace(name, std::move(s)).first->second;
}

int max_disparity(const sim::Scenario& s) {
  // Enough for the nearest person the scenarios place (>= 1 m), rounded up to 16.
  const double f = s.setup.depth.intrinsics().fx;
  const int d = static_cast<int>(std::ceil(f * s.stereo.baseline_m / 1.0));
  return (d + 15) / 16 * 16;
}

struct DepthScore {
  long person_pixels = 0, matched = 0, within_5_percent = 0;
  std::vector<double> relative_errors;
  double coverage() const { return person_pixels ? static_cast<double>(matched) / person_pixels : 0; }
  double median_error() const {
    std::vector<double> e = relative_errors;
    if (e.empty()) return 1;
    std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
    return e[e.size() / 2];
  }
};

// Person pixels (labels > 0) with a true depth: does the map give one, and how far off is it.
void score(const DisparityMap& d, const sim::RenderedFrame& f, double fb, DepthScore& s) {
  for (int y = 10; y < d.shape.height - 10; ++y)
    for (int x = 10; x < d.shape.width - 10; ++x) {
      const float z = f.depth.at(x, y);
      if (f.labels.at<uint16_t>(y, x) == 0 || !(z > 0)) continue;
      ++s.person_pixels;
      const uint16_t v = d.at(x, y);
      if (v == 0) continue;
      ++s.matched;
      const double err = std::abs(fb * kDisparityScale / v - z) / z;
      s.relative_errors.push_back(err);
      s.within_5_percent += err <= 0.05;
    }
}

struct Run {
  DepthScore depth;
  std::vector<DisparityMap> maps;
  std::vector<GrayImage> masks;
};

Run run(Backend& backend, const Sequence& s) {
  const ImageShape shape{s.empty.left.cols, s.empty.left.rows};
  SubtractionStereo stereo(backend, default_block_match_params(shape, max_disparity(s.scenario)));
  stereo.learn(to_gray_image(s.empty.left), to_gray_image(s.empty.right));
  const double fb = s.scenario.setup.depth.intrinsics().fx * s.scenario.stereo.baseline_m;
  Run r;
  for (const sim::RenderedFrame& f : s.frames) {
    SubtractionResult out = stereo.compute(to_gray_image(f.left), to_gray_image(f.right));
    score(out.disparity, f, fb, r.depth);
    r.maps.push_back(std::move(out.disparity));
    r.masks.push_back(to_gray_image(out.masks.left.foreground));
  }
  return r;
}

void check(const std::string& name, double min_coverage, double max_median_error) {
  const Sequence& s = sequence(name);
  const Run cpu = run(test::cpu_backend(), s);
  std::printf("[ subtraction ] %s cpu: %ld person pixels, %.3f matched, median depth error %.2f%%, %.3f within 5%%\n",
              name.c_str(), cpu.depth.person_pixels, cpu.depth.coverage(), 100 * cpu.depth.median_error(),
              cpu.depth.matched ? static_cast<double>(cpu.depth.within_5_percent) / cpu.depth.matched : 0.0);
  EXPECT_GT(cpu.depth.person_pixels, 20000) << "too few person pixels to measure";
  EXPECT_GE(cpu.depth.coverage(), min_coverage);
  EXPECT_LE(cpu.depth.median_error(), max_median_error);

  // Foreground-only matching = full-frame matching at the mask's pixels, 0 elsewhere.
  const ImageShape shape{s.empty.left.cols, s.empty.left.rows};
  BlockMatcher full(test::cpu_backend(), default_block_match_params(shape, max_disparity(s.scenario)), false);
  for (size_t k = 0; k < s.frames.size(); ++k) {
    const DisparityMap whole = full.compute(to_gray_image(s.frames[k].left), to_gray_image(s.frames[k].right));
    size_t differ = 0, outside = 0;
    for (size_t i = 0; i < whole.values.size(); ++i) {
      if (cpu.masks[k].pixels[i] != 0)
        differ += cpu.maps[k].values[i] != whole.values[i];
      else
        outside += cpu.maps[k].values[i] != 0;
    }
    EXPECT_EQ(differ, 0u) << "frame " << k << ": foreground pixels differ from the full-frame map";
    EXPECT_EQ(outside, 0u) << "frame " << k << ": disparities outside the foreground";
  }

  VKP_REQUIRE_VULKAN(vk);
  const Run gpu = run(*vk, s);
  for (size_t k = 0; k < cpu.maps.size(); ++k) {
    EXPECT_EQ(cpu.masks[k].pixels, gpu.masks[k].pixels) << "frame " << k << ": masks differ between backends";
    EXPECT_EQ(cpu.maps[k].values, gpu.maps[k].values) << "frame " << k << ": maps differ between backends";
  }
}

// Floors below the measured figures (seed 11: overhead 0.961 matched, 1.89% median error;
// robot-thermal 0.958, 0.78%), far above what a wrong mask or map gets: an empty mask matches
// nothing, and a map off by one disparity step is 2-10% off at these distances.
TEST(SubtractionStereo, OverheadPeopleGetTheirDepth) { check("overhead", 0.9, 0.03); }

TEST(SubtractionStereo, RobotThermalPeopleGetTheirDepth) { check("robot-thermal", 0.9, 0.015); }

// vkpeople disparity --background L0,R0: the same map as SubtractionStereo, and one-line errors.
TEST(SubtractionStereo, CommandLineBackgroundOption) {
  const Sequence& s = sequence("robot-thermal");
  const auto dir = test::temp_dir("subtraction_cli");
  const auto file = [&](const char* name) { return (dir / name).string(); };
  ASSERT_TRUE(cv::imwrite(file("l0.png"), s.empty.left) && cv::imwrite(file("r0.png"), s.empty.right));
  ASSERT_TRUE(cv::imwrite(file("l.png"), s.frames[0].left) && cv::imwrite(file("r.png"), s.frames[0].right));
  const std::string views = "disparity --left " + file("l.png") + " --right " + file("r.png") +
                            " --max-disparity " + std::to_string(max_disparity(s.scenario)) + " --backend cpu";
  const auto r = test::run_vkpeople(views + " --background " + file("l0.png") + "," + file("r0.png") + " --out " +
                                        file("d.png") + " --json",
                                    "2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"background\": true"), std::string::npos) << r.out;
  const ImageShape shape{s.empty.left.cols, s.empty.left.rows};
  SubtractionStereo direct(test::cpu_backend(), default_block_match_params(shape, max_disparity(s.scenario)));
  direct.learn(to_gray_image(s.empty.left), to_gray_image(s.empty.right));
  EXPECT_EQ(read_disparity_png(file("d.png")).values,
            direct.compute(to_gray_image(s.frames[0].left), to_gray_image(s.frames[0].right)).disparity.values);

  for (const std::string& bad : {file("l0.png"), file("l0.png") + ",", file("l0.png") + "," + file("nope.png")}) {
    const auto e = test::run_vkpeople(views + " --background " + bad + " --out " + file("bad.png"));
    EXPECT_NE(e.status, 0) << bad;
    EXPECT_EQ(std::count(e.out.begin(), e.out.end(), '\n'), 1) << e.out;
    EXPECT_FALSE(std::filesystem::exists(file("bad.png")));
  }
  const auto both = test::run_vkpeople(views + " --background " + file("l0.png") + "," + file("r0.png") +
                                       " --foreground " + file("l0.png") + " --out " + file("bad.png"));
  EXPECT_NE(both.status, 0);
  EXPECT_NE(both.out.find("give one of them"), std::string::npos) << both.out;
}

}  // namespace
}  // namespace vkp
