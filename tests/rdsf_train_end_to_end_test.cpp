// A tiny end-to-end training on a few simulated frames: a valid model file, a report with the
// phases, and held-out positives scored above held-out negatives; and the command's errors.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>

#include <gtest/gtest.h>

#include "train/rdsf/rdsf_trainer.h"
#include "train/rdsf/rdsf_training_set.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "test_support.h"

namespace vkp::rdsf {
namespace {

std::string dataset(const std::string& scenario, uint64_t seed, int frames) {
  const auto d = test::temp_dir("rdsf-train-e2e-" + scenario + std::to_string(seed)) / "data";
  sim::write_dataset(sim::make_scenario(scenario, seed, frames), d.string(), {});
  return d.string();
}

// Probability that a random held-out positive outscores a random held-out negative, for the
// boosted sum without the soft cascade (a few frames are too few to calibrate its thresholds).
double auc(Model m, const std::vector<std::string>& dirs) {
  for (auto& w : m.weak) w.reject_below = -std::numeric_limits<float>::infinity();
  Detector det(test::cpu_backend(), m);
  std::vector<float> pos, neg;
  const SampleOptions o;
  for_each_frame(test::cpu_backend(), open_datasets(dirs, "--held-out"), m, o, 1, [&](const LoadedFrame& f) {
    std::mt19937_64 rng = frame_rng(99, f.dataset, f.frame);
    std::vector<Window> ws;
    std::vector<int8_t> labels;
    for (auto& s : frame_samples(det, f.depth, *f.camera, f.ground, f.people, o, rng)) {
      ws.push_back(s.window);
      labels.push_back(s.label);
    }
    const auto scores = det.score(f.depth, ws);
    for (size_t i = 0; i < ws.size(); ++i)
      (labels[i] > 0 ? pos : neg).push_back(scores[i].rejected ? -1e9f : scores[i].score);
  });
  double wins = 0;
  for (float p : pos)
    for (float n : neg) wins += p > n ? 1.0 : p == n ? 0.5 : 0.0;
  return wins / (static_cast<double>(pos.size()) * neg.size());
}

TEST(RdsfTrainEndToEnd, TinyTrainingSeparatesHeldOutWindows) {
  TrainOptions o;
  // Two corridors: one corridor's ten frames hold too few of the objects a corridor may hold
  // (partitions, robots, plants) for a held-out one.
  o.data = {dataset("corridor", 31, 10), dataset("corridor", 34, 10)};
  o.calibration_every = 3;
  o.held_out = {dataset("corridor", 32, 5)};
  o.boost.rounds = 20;
  o.seed = 3;
  const TrainResult r = train_rdsf(test::cpu_backend(), o, nullptr);
  EXPECT_EQ(r.model.weak.size(), 20u);
  const auto path = test::temp_dir("rdsf-train-e2e-model") / "m.json";
  write_model(path.string(), r.model);
  const Model back = read_model(path.string());
  EXPECT_EQ(back.weak.size(), 20u);
  EXPECT_FLOAT_EQ(back.threshold, r.model.threshold);
  // The cascade is on: later stages never demand less than -inf, and some demand more.
  EXPECT_TRUE(std::any_of(back.weak.begin(), back.weak.end(), [](const WeakClassifier& w) { return std::isfinite(w.reject_below); }));
  const auto& e = r.report.at("held_out_evaluation");
  EXPECT_GT(e.at("positives").get<int>(), 10);
  EXPECT_GT(e.at("with_occlusion").at("detection_rate").get<double>(), 0.05);  // chance at 1% FP is 1%
  const auto& n = r.report.at("samples");
  EXPECT_GT(n.at("boosted").at("mined").get<int>() + n.at("calibration").at("mined").get<int>(), 0);
  EXPECT_GT(auc(r.model, o.held_out), 0.7);  // chance is 0.5; 10 frames of one corridor give ~0.8
}

TEST(RdsfTrainEndToEnd, CascadeOfStagesRejectsOnlyAtStageEndsAndPrunesTheBoosting) {
  TrainOptions o;
  o.data = {dataset("crowd", 35, 10)};  // a crowd: the first stages cannot separate every window
  o.held_out = {dataset("crowd", 36, 4)};
  o.calibration_every = 3;
  o.boost.rounds = 20;
  o.seed = 3;
  o.mining_rounds = 0;
  o.cascade.stages = true;
  o.cascade.stage_loss = 0.05;
  const TrainResult r = train_rdsf(test::cpu_backend(), o, nullptr);
  ASSERT_EQ(r.model.weak.size(), 20u);
  for (size_t t = 0; t < r.model.weak.size(); ++t) {
    const bool stage_end = t + 1 == 4 || t + 1 == 8 || t + 1 == 16;
    EXPECT_EQ(std::isfinite(r.model.weak[t].reject_below), stage_end) << "after weak classifier " << t + 1;
  }
  const auto& stages = r.report.at("phases").at(1).at("stages");
  ASSERT_EQ(stages.size(), 3u);
  int removed = 0;
  for (const auto& s : stages) removed += s.at("boosted_samples_removed").get<int>();
  EXPECT_GT(removed, 0) << "some boosted windows fall below a stage and leave the boosting: " << stages.dump();
  // Each stage rejects at most 5% of the calibration positives still alive: three at most 1 - 0.95^3.
  EXPECT_LE(stages.back().at("calibration_positives_rejected").get<double>(), 1 - std::pow(0.95, 3) + 1e-9);
  const auto& e = r.report.at("held_out_evaluation");
  EXPECT_GT(e.at("scan_windows_clear_of_people").get<int>(), 0) << "the held-out crowd has windows away from people";

  // The early stages (within 8 weak classifiers) on a budget of their own: they reject more than
  // the later stages' 5% each would allow, and no more than their own 25% each.
  o.cascade.early_stage_loss = 0.25;
  const TrainResult early = train_rdsf(test::cpu_backend(), o, nullptr);
  const auto& early_stages = early.report.at("phases").at(1).at("stages");
  ASSERT_EQ(early_stages.size(), 3u);
  const double after_8 = early_stages.at(1).at("calibration_positives_rejected").get<double>();
  EXPECT_GT(after_8, 1 - std::pow(0.95, 2)) << early_stages.dump();
  EXPECT_LE(after_8, 1 - std::pow(0.75, 2) + 1e-9);
  EXPECT_GT(early.report.at("held_out_evaluation").at("negatives_rejected_within_8").get<double>(),
            e.at("negatives_rejected_within_8").get<double>());
}

TEST(RdsfTrainEndToEnd, SameSeedTrainsTheSameModel) {
  TrainOptions o;
  o.data = {dataset("corridor", 33, 6)};
  o.calibration_every = 3;
  o.boost.rounds = 8;
  o.seed = 5;
  const Model a = train_rdsf(test::cpu_backend(), o, nullptr).model;
  const Model b = train_rdsf(test::cpu_backend(), o, nullptr).model;
  ASSERT_EQ(a.weak.size(), b.weak.size());
  for (size_t t = 0; t < a.weak.size(); ++t) {
    EXPECT_EQ(a.weak[t].rect_a, b.weak[t].rect_a);
    EXPECT_EQ(a.weak[t].rect_b, b.weak[t].rect_b);
    EXPECT_EQ(a.weak[t].lut, b.weak[t].lut);
    EXPECT_EQ(a.weak[t].reject_below, b.weak[t].reject_below);
  }
  EXPECT_EQ(a.threshold, b.threshold);
  o.seed = 6;
  const Model c = train_rdsf(test::cpu_backend(), o, nullptr).model;
  bool differs = false;
  for (size_t t = 0; t < a.weak.size(); ++t) differs |= a.weak[t].rect_a != c.weak[t].rect_a || a.weak[t].rect_b != c.weak[t].rect_b;
  EXPECT_TRUE(differs);
}

// The search runs on the backend given; its integer arithmetic makes the boosted weak
// classifiers identical on both. Without mining: mining scores full frames with rdsf_score, whose
// floats the backends hold only to a tolerance, so a window at the threshold could change the set.
TEST(RdsfTrainEndToEnd, CpuAndVulkanTrainTheSameWeakClassifiers) {
  VKP_REQUIRE_VULKAN(vulkan);
  TrainOptions o;
  o.data = {dataset("corridor", 34, 6)};
  o.calibration_every = 3;
  o.boost.rounds = 8;
  o.mining_rounds = 0;
  o.seed = 7;
  const TrainResult a = train_rdsf(test::cpu_backend(), o, nullptr);
  const TrainResult b = train_rdsf(*vulkan, o, nullptr);
  ASSERT_EQ(a.model.weak.size(), b.model.weak.size());
  for (size_t t = 0; t < a.model.weak.size(); ++t) {
    EXPECT_EQ(a.model.weak[t].rect_a, b.model.weak[t].rect_a) << t;
    EXPECT_EQ(a.model.weak[t].rect_b, b.model.weak[t].rect_b) << t;
    EXPECT_EQ(a.model.weak[t].lut, b.model.weak[t].lut) << t;
    EXPECT_EQ(a.model.weak[t].reject_below, b.model.weak[t].reject_below) << t;
  }
  EXPECT_EQ(a.report.at("phases").at(1).at("last_z"), b.report.at("phases").at(1).at("last_z"));
}

TEST(RdsfTrainEndToEnd, CommandErrorsAreOneLineNamingTheArgument) {
  const auto run = [](const std::string& args) {
    const std::string cmd = std::string(VKP_BINARY_DIR) + "/bin/vkpeople " + args + " 2>&1";
    std::string out;
    FILE* p = popen(cmd.c_str(), "r");
    std::array<char, 4096> buf;
    while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
    const int st = pclose(p);
    return std::make_pair(WIFEXITED(st) ? WEXITSTATUS(st) : -1, out);
  };
  const auto missing = test::temp_dir("rdsf-train-cli") / "nowhere";
  auto [status, out] = run("train rdsf --data " + missing.string() + " --out " + (missing.parent_path() / "m.json").string());
  EXPECT_EQ(status, 1) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_NE(out.find("--data"), std::string::npos) << out;
  EXPECT_NE(out.find(missing.string()), std::string::npos) << out;
  std::tie(status, out) = run("train rdsf --out m.json");
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("--data"), std::string::npos) << out;
}

}  // namespace
}  // namespace vkp::rdsf
