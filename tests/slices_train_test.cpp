// `vkpeople train slices` end to end on a few simulated frames: a threshold the detector reads
// back and that finds people on held-out frames, and the threshold rule by hand.
#include <gtest/gtest.h>

#include <filesystem>

#include <vkpeople/io.hpp>

#include "engine/slices/slices_detector.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "test_support.h"
#include "train/slices/slices_trainer.h"

namespace vkp::slices {
namespace {

std::string dataset(const std::string& scenario, uint64_t seed, int frames) {
  const auto d = test::temp_dir("slices-train-" + scenario + std::to_string(seed)) / "data";
  sim::write_dataset(sim::make_scenario(scenario, seed, frames), d.string(), {});
  return d.string();
}

TEST(SlicesThreshold, MaximisesF1OverPeopleAndFalseAlarms) {
  // Frame 0: two people, person 0 fitted at 0.10 and 0.30, person 1 at 0.25; false alarms at
  // 0.20 and 0.50. Frame 1: one person never fitted, a false alarm at 0.05.
  std::vector<FrameCandidates> frames(2);
  frames[0].people = 2;
  frames[0].candidates = {{0.10, 0, false}, {0.30, 0, false}, {0.25, 1, false}, {0.20, -1, true}, {0.50, -1, true}};
  frames[1].people = 1;
  frames[1].candidates = {{0.05, -1, true}};
  nlohmann::json stats;
  const double t = best_error_threshold(frames, &stats);
  // Just above 0.10: TP 1, FP 1, FN 2 -> F1 0.4; just above 0.25: TP 2, FP 2, FN 1 -> 4/7.
  EXPECT_GT(t, 0.25);
  EXPECT_LT(t, 0.2500001);
  EXPECT_EQ(stats["tp"], 2);
  EXPECT_EQ(stats["fp"], 2);
  EXPECT_EQ(stats["fn"], 1);
  EXPECT_NEAR(stats["f1"].get<double>(), 4.0 / 7.0, 1e-12);
}

TEST(SlicesThreshold, TheDistanceLimitDropsFarFalseAlarms) {
  // Two people near (errors 0.1, 0.2); false alarms at 0.15 near and at 0.05 and 0.12 far (8 m);
  // a third person far, found at 0.3.
  std::vector<FrameCandidates> frames(1);
  frames[0].people = 3;
  frames[0].candidates = {{0.10, 0, false, 3}, {0.20, 1, false, 4}, {0.15, -1, true, 3.5},
                          {0.05, -1, true, 8},  {0.12, -1, true, 8}, {0.30, 2, false, 8}};
  Model m;
  const nlohmann::json r = choose_max_distance(frames, {5, 9}, m);
  ASSERT_EQ(r.size(), 2u);
  // Within 5 m: TP 2, FP 1, FN 1 -> F1 4/6. Within 9 m the best is all six below 0.3 + eps:
  // TP 3, FP 3 -> F1 6/9; or below 0.2 + eps: TP 2, FP 3, FN 1 -> 4/8.
  EXPECT_NEAR(r[0]["at_threshold"]["f1"].get<double>(), 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(r[1]["at_threshold"]["f1"].get<double>(), 6.0 / 9.0, 1e-12);
  EXPECT_EQ(m.max_distance_m, 5);  // a tie goes to the first
  EXPECT_GT(m.max_error, 0.2);
  EXPECT_LT(m.max_error, 0.2000001);
}

TEST(SlicesTrainEndToEnd, TinyTrainingFindsHeldOutPeople) {
  TrainOptions o;
  o.data = {dataset("office", 71, 6), dataset("crowd", 72, 6)};
  o.held_out = {dataset("office", 73, 6)};
  o.floods = {{true, 5}, {false, 3}};  // two of the four fills, both start rules, eq. 4 one way
  o.over_maxima = {false};
  const TrainResult r = train_slices(test::cpu_backend(), o, nullptr);
  const auto& rep = r.report;
  EXPECT_GT(rep["training"]["at_threshold"]["people"].get<int>(), 5) << rep.dump();
  EXPECT_GT(r.model.max_error, 0.0);
  EXPECT_LT(r.model.max_error, 1.0);
  const auto& held = rep["held_out_evaluation"];
  EXPECT_GT(held["recall"].get<double>(), 0.3) << held.dump();
  EXPECT_GT(held["precision"].get<double>(), 0.3) << held.dump();

  const auto dir = test::temp_dir("slices-train-model");
  const std::string path = (dir / "slices.json").string();
  write_model(path, r.model);
  const Model back = read_model(path);
  EXPECT_DOUBLE_EQ(back.max_error, r.model.max_error);
  Detector det(test::cpu_backend(), back);
  const SimDataset ds = open_dataset(o.held_out[0]);
  const DepthFrame depth = read_depth_png(ds.frames[0].path("depth"), ds.camera.depth.intrinsics());
  const FrameResult f = det.detect(depth, *ds.truth.ground_plane);
  EXPECT_FALSE(f.candidates.empty());
}

}  // namespace
}  // namespace vkp::slices
