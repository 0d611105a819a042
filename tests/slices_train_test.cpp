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
