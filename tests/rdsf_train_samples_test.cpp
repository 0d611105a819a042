// Training samples from a small simulated dataset: the same seed gives the same windows, another
// seed other ones, and every window is where its label says (positives on people, negatives away).
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "train/rdsf/rdsf_training_set.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "test_support.h"

namespace vkp::rdsf {
namespace {

const std::string& corridor_dataset() {
  static const std::string dir = [] {
    const auto d = test::temp_dir("rdsf-train-samples") / "corridor";
    sim::write_dataset(sim::make_scenario("corridor", 21, 4), d.string(), {});
    return d.string();
  }();
  return dir;
}

struct Drawn {
  std::vector<Sample> samples;
  std::vector<std::vector<TruthOnFloor>> people;  // per sample
};

Drawn draw(uint64_t seed, const SampleOptions& o = {}) {
  const Model model;
  const Detector det(test::cpu_backend(), model);
  Drawn d;
  for_each_frame(test::cpu_backend(), open_datasets({corridor_dataset()}, "--data"), model, o, 1,
                 [&](const LoadedFrame& f) {
                   std::mt19937_64 rng = frame_rng(seed, f.dataset, f.frame);
                   for (Sample& s : frame_samples(det, f.depth, *f.camera, f.ground, f.people, o, rng)) {
                     d.samples.push_back(std::move(s));
                     d.people.push_back(f.people);
                   }
                 });
  return d;
}

TEST(RdsfTrainSamples, SameSeedSameWindowsOtherSeedOtherWindows) {
  const Drawn a = draw(3), b = draw(3), c = draw(4);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].window.floor_point, b.samples[i].window.floor_point);
    EXPECT_EQ(a.samples[i].label, b.samples[i].label);
  }
  bool differs = a.samples.size() != c.samples.size();
  for (size_t i = 0; !differs && i < a.samples.size(); ++i)
    differs = a.samples[i].window.floor_point != c.samples[i].window.floor_point;
  EXPECT_TRUE(differs);
}

TEST(RdsfTrainSamples, LabelsMatchWhereTheWindowsStand) {
  const SampleOptions o;
  const Drawn d = draw(5, o);
  int pos = 0, neg = 0;
  for (size_t i = 0; i < d.samples.size(); ++i) {
    const Sample& s = d.samples[i];
    const double dist = floor_distance_to_people(s.window.floor_point, d.people[i]);
    if (s.label > 0) {
      ++pos;
      EXPECT_EQ(s.kind, SampleKind::kPositive);
      EXPECT_LE(dist, o.jitter_m * std::sqrt(2.0) + 1e-9);  // within the jitter square
    } else {
      ++neg;
      EXPECT_GE(dist, s.kind == SampleKind::kNearMiss ? o.near_min_m : o.clearance_m) << kind_name(s.kind);
    }
  }
  EXPECT_GT(pos, 0);
  EXPECT_GT(neg, pos);
}

TEST(RdsfTrainSamples, DatasetWithoutScenarioIsAOneLineError) {
  const auto dir = test::temp_dir("rdsf-train-not-a-dataset");
  try {
    open_datasets({dir.string()}, "--data");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("--data"), std::string::npos) << msg;
    EXPECT_NE(msg.find(dir.string()), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace vkp::rdsf
