// Foreground masks on simulated stereo sequences: pixel precision and recall against the true
// person pixels of both views (the simulator's labels), per scenario, on both backends. The
// model learns from the person-free views the dataset carries, then runs frame by frame.
// The figures are printed ("[ mask ] ...") and quoted in docs/methods/background_subtraction.md.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "engine/background/background_model.h"
#include "eval/mask_score.h"
#include "sim/background_views.h"
#include <vkpeople/io.hpp>
#include "sim/dataset_writer.h"
#include "sim/simulator.h"
#include "test_support.h"

namespace vkp {
namespace {

struct SequenceScore {
  MaskScore left, right;
  std::vector<cv::Mat> masks;  // every frame's two cleaned masks, to compare backends
};

constexpr int kFrames = 8;

const std::vector<sim::RenderedFrame>& frames_of(const std::string& scenario) {
  static std::map<std::string, std::vector<sim::RenderedFrame>> cache;  // rendered once per run
  auto& f = cache[scenario];
  if (f.empty()) {
    const sim::Scenario s = sim::make_scenario(scenario, 3, kFrames);
    for (int k = 0; k < kFrames; ++k) f.push_back(sim::render_frame(s, k));
  }
  return f;
}

SequenceScore evaluate(Backend& backend, const std::string& scenario) {
  const sim::Scenario s = sim::make_scenario(scenario, 3, kFrames);
  const sim::BackgroundViews bg = sim::render_background_views(s);
  StereoBackground model(backend, {bg.left.cols, bg.left.rows});
  model.learn(bg.left, bg.right);
  SequenceScore out;
  for (const sim::RenderedFrame& f : frames_of(scenario)) {
    const StereoMasks m = model.apply(f.left, f.right);
    out.left += score_mask(m.left.foreground, f.labels);
    out.right += score_mask(m.right.foreground, f.right_labels);
    out.masks.push_back(m.left.foreground);
    out.masks.push_back(m.right.foreground);
  }
  return out;
}

void report(const std::string& scenario, const std::string& backend, const SequenceScore& r) {
  std::printf("[ mask ] %s %s: left precision %.3f recall %.3f, right precision %.3f recall %.3f (%d frames)\n",
              scenario.c_str(), backend.c_str(), r.left.precision(), r.left.recall(), r.right.precision(),
              r.right.recall(), kFrames);
}

// Floors below the measured figures (docs/methods/background_subtraction.md) with a margin for
// other seeds' luck, well above what a trivial mask gets: all-foreground has the person
// fraction as precision (< 0.1 here), an empty mask has recall 0.
struct Floors {
  double precision, recall;
};

void check(const std::string& scenario, const Floors& floors) {
  const SequenceScore cpu = evaluate(test::cpu_backend(), scenario);
  report(scenario, "cpu", cpu);
  for (const MaskScore* s : {&cpu.left, &cpu.right}) {
    EXPECT_GT(s->true_positive + s->false_negative, 10000) << "too few person pixels to measure";
    EXPECT_GE(s->precision(), floors.precision);
    EXPECT_GE(s->recall(), floors.recall);
  }
  VKP_REQUIRE_VULKAN(vk);
  const SequenceScore gpu = evaluate(*vk, scenario);
  report(scenario, "vulkan", gpu);
  ASSERT_EQ(cpu.masks.size(), gpu.masks.size());
  for (size_t i = 0; i < cpu.masks.size(); ++i)
    EXPECT_EQ(cv::countNonZero(cpu.masks[i] != gpu.masks[i]), 0) << "mask " << i << " differs between backends";
}

TEST(BackgroundSimEval, OverheadMasks) { check("overhead", {0.93, 0.92}); }

TEST(BackgroundSimEval, RobotThermalMasks) { check("robot-thermal", {0.95, 0.95}); }

TEST(BackgroundSimEval, BackgroundViewsAreTheFramesWithoutPeople) {
  // Off the people the views agree with a frame to the noise (sigma 2 per image, no cast
  // shadows in the simulator); on them they do not.
  const sim::Scenario s = sim::make_scenario("overhead", 3, kFrames);
  const sim::BackgroundViews bg = sim::render_background_views(s);
  const sim::RenderedFrame& f = frames_of("overhead")[0];
  cv::Mat diff;
  cv::absdiff(bg.left, f.left, diff);
  const cv::Mat person = f.labels != 0;
  EXPECT_LT(cv::mean(diff, ~person)[0], 3.0);
  EXPECT_GT(cv::mean(diff, person)[0], 10.0);
  const sim::BackgroundViews again = sim::render_background_views(s);
  EXPECT_EQ(cv::countNonZero(again.left != bg.left) + cv::countNonZero(again.right != bg.right), 0);
}

TEST(BackgroundSimEval, StereoDatasetsCarryTheBackgroundViews) {
  const auto dir = test::temp_dir("sim-background") / "data";
  sim::write_dataset(sim::make_scenario("overhead", 3, 1), dir.string(), {});
  const SimDataset d = open_dataset(dir.string());
  ASSERT_EQ(d.background.size(), 2u);
  const sim::BackgroundViews bg = sim::render_background_views(sim::make_scenario("overhead", 3, 1));
  const cv::Mat left = cv::imread(d.background.at("background_left"), cv::IMREAD_UNCHANGED);
  const cv::Mat right = cv::imread(d.background.at("background_right"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(left.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(left != bg.left) + cv::countNonZero(right != bg.right), 0);
  // Scenarios without stereo have none.
  const auto office = test::temp_dir("sim-background-office") / "data";
  sim::write_dataset(sim::make_scenario("office", 3, 1), office.string(), {});
  EXPECT_TRUE(open_dataset(office.string()).background.empty());
}

}  // namespace
}  // namespace vkp
