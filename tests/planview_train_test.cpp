// `vkpeople train planview` end to end on a few simulated frames: a model the detector reads, the
// export of OpenCV's SVM that classifies every training sample as OpenCV does, a held-out
// confusion better than chance, and the labelling rules by hand.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/planview/planview_detector.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "test_support.h"
#include "train/planview/planview_samples.h"
#include "train/planview/planview_trainer.h"

namespace vkp::planview {
namespace {

std::string dataset(const std::string& scenario, uint64_t seed, int frames) {
  const auto d = test::temp_dir("planview-train-" + scenario + std::to_string(seed)) / "data";
  sim::write_dataset(sim::make_scenario(scenario, seed, frames), d.string(), {});
  return d.string();
}

Candidate candidate_at(const Eigen::Vector3d& floor_point, bool described = true) {
  Candidate c;
  c.floor_point = floor_point;
  if (described) c.features.assign(16, 0.1);
  return c;
}

TEST(PlanViewLabels, NearestPersonTakesOneBlobAndTheRestAreNegativeOrLeftOut) {
  const std::vector<TruthPerson> people = {{{0, 1, 3}, 1.0, 10.0},    // facing the camera: frontal
                                           {{2, 1, 3}, 1.0, 95.0},    // side on: profile
                                           {{-2, 1, 3}, 0.3, 0.0}};   // mostly hidden: don't care
  const std::vector<Candidate> c = {candidate_at({0.1, 1, 3}), candidate_at({0.2, 1, 3.1}),  // both near person 0
                                    candidate_at({2, 1, 3.2}), candidate_at({-2, 1, 3}),
                                    candidate_at({0, 1, 6}), candidate_at({0, 1, 7}, false)};
  const std::vector<int> label = label_candidates(c, people, LabelOptions{});
  EXPECT_EQ(label, (std::vector<int>{kFrontal, -1, kProfile, -1, kNegative, -1}));
  EXPECT_EQ(class_of_facing(170, LabelOptions{}), kFrontal);  // its back to the camera
  EXPECT_EQ(class_of_facing(60, LabelOptions{}), kProfile);
}

TEST(PlanViewTrainEndToEnd, TinyTrainingClassifiesHeldOutBlobs) {
  TrainOptions o;
  o.data = {dataset("crowd", 61, 8), dataset("office", 62, 8), dataset("corridor", 63, 8)};
  o.held_out = {dataset("crowd", 64, 6)};
  o.thresholds = {0.006, 0.01};
  o.folds = 3;
  const TrainResult r = train_planview(test::cpu_backend(), o, nullptr);
  const auto& rep = r.report;
  // The export is OpenCV's model with its numbers rounded to 6 decimals: at most a sample or two
  // on the boundary may change sides.
  EXPECT_LE(rep["svm"]["export_disagreements"].get<int>(), 2) << rep["svm"].dump();
  EXPECT_GT(rep["segmentation"]["people_with_a_blob"].get<double>(), 0.5) << rep["segmentation"].dump();
  const auto& conf = rep["held_out_evaluation"]["confusion"];
  // People against the rest on unseen frames: most people found, most negatives rejected.
  const double people = conf["frontal"]["frontal"].get<double>() + conf["frontal"]["profile"].get<double>() +
                        conf["profile"]["frontal"].get<double>() + conf["profile"]["profile"].get<double>();
  const double people_total = people + conf["frontal"]["negative"].get<double>() + conf["profile"]["negative"].get<double>();
  ASSERT_GT(people_total, 5) << conf.dump();
  EXPECT_GT(people / people_total, 0.6) << conf.dump();
  EXPECT_GT(conf["negative"]["accuracy"].get<double>(), 0.5) << conf.dump();

  const auto dir = test::temp_dir("planview-train-model");
  const std::string path = (dir / "planview.json").string();
  write_model(path, r.model);
  const Model back = read_model(path);
  Detector det(test::cpu_backend(), back);
  const SimDataset held = open_dataset(o.held_out[0]);
  const DepthFrame depth = read_depth_png(held.frames[0].path("depth"), held.camera.depth.intrinsics());
  const FrameResult f = det.detect(depth, *held.truth.ground_plane);
  EXPECT_FALSE(f.candidates.empty());
}

}  // namespace
}  // namespace vkp::planview
