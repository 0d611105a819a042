// Seed 002's stereo detector on simulated robot-thermal sequences (the stereo head among people
// and human-shaped distractors): the segments alone and the segments that pass the head-shoulder
// verification, matched to the truth at DESIGN.md's 0.5 m floor distance, people at least half
// visible (the rest don't-care). Seeds 95x/96x were never tuned on (tuning used 9xxx seeds); the
// bars sit below the measured figures with margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <vkpeople/io.hpp>
#include <vkpeople/vkpeople.hpp>

#include "engine/stereo_segments/stereo_pipeline.h"
#include "eval/evaluation.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "test_support.h"

namespace vkp {
namespace {

struct Scores {
  Evaluation segments, verified;
};

std::string write_sequence(uint64_t seed, int frames) {
  const auto dir = test::temp_dir("stereo-segments-" + std::to_string(seed)) / "data";
  sim::WriteOptions o;
  o.threads = 2;
  sim::write_dataset(sim::make_scenario("robot-thermal", seed, frames), dir.string(), o);
  return dir.string();
}

Detection as_detection(const seg::StereoSegment& s) {
  Detection d;
  d.center = s.center;
  d.height = s.height;
  d.box = s.box;
  d.score = s.verification.score;
  d.method = "stereo-segments";
  return d;
}

// Every frame through the pipeline; two prediction files: every segment, and the verified ones.
Scores score_sequence(const std::string& dir) {
  const SimDataset ds = open_dataset(dir);
  seg::StereoSegmentsPipeline pipeline(test::cpu_backend(), std::nullopt);
  DetectionsFile all, verified;
  for (size_t i = 0; i < ds.frames.size(); ++i) {
    const seg::PipelineResult r = pipeline.run(read_dataset_stereo_frame(ds, i));
    FrameDetections a, v;
    a.frame = v.frame = ds.frames[i].index;
    for (const seg::StereoSegment& s : r.frame.segments) {
      if (s.pixels == 0) continue;
      a.detections.push_back(as_detection(s));
      if (s.verification.accepted) v.detections.push_back(as_detection(s));
      std::printf("  frame %zu segment %d cols %d-%d d* %.2f px (%.2f m) at (%.2f, %.2f, %.2f) pixels %d: N_k %.2f %s\n",
                  i, s.label, s.yd.col_lo, s.yd.col_hi, s.yd.d_star, r.frame.params.depth_m(s.yd.d_star),
                  s.center.x(), s.center.y(), s.center.z(), s.pixels, s.verification.score,
                  s.verification.accepted ? "accepted" : s.verification.rejected_by.c_str());
    }
    all.frames.push_back(a);
    verified.frames.push_back(v);
  }
  const DetectionsFile truth = read_detections(dir + "/truth.json");
  for (const FrameDetections& f : truth.frames)
    for (const Detection& p : f.detections)
      std::printf("  truth frame %d id %d at (%.2f, %.2f, %.2f) visible %.2f\n", f.frame, p.id.value_or(-1),
                  p.center.x(), p.center.y(), p.center.z(), p.visible.value_or(0));
  EvalOptions o;
  o.min_visible = 0.5;
  return {evaluate(truth, all, o), evaluate(truth, verified, o)};
}

void add(Evaluation& sum, const Evaluation& e) {
  sum.truths += e.truths;
  sum.tp += e.tp;
  sum.fp += e.fp;
  sum.fn += e.fn;
}

void print(const char* what, const Evaluation& e) {
  std::printf("%s: people %d, found %d, false %d: recall %.2f, precision %.2f\n", what, e.truths, e.tp, e.fp,
              e.truths ? double(e.tp) / e.truths : 0.0, e.tp + e.fp ? double(e.tp) / (e.tp + e.fp) : 0.0);
}

std::vector<uint64_t> seeds_to_run(std::vector<uint64_t> fallback) {
  const char* env = std::getenv("VKP_SEGMENTS_SEEDS");  // for tuning runs on other seeds
  if (env == nullptr) return fallback;
  std::vector<uint64_t> out;
  std::istringstream in(env);
  for (uint64_t s; in >> s;) out.push_back(s);
  return out;
}

TEST(StereoSegmentsSim, FindsMostPeopleOnUnseenRobotThermalSequences) {
  Scores sum;
  for (uint64_t seed : seeds_to_run({951, 957, 962, 968})) {
    std::printf("robot-thermal seed %llu\n", static_cast<unsigned long long>(seed));
    const Scores s = score_sequence(write_sequence(seed, 4));
    print("  segments", s.segments);
    print("  verified", s.verified);
    add(sum.segments, s.segments);
    add(sum.verified, s.verified);
  }
  print("segments alone", sum.segments);
  print("with verification", sum.verified);
  // Measured on seeds 951, 957, 962, 968 (4 frames each, 40 people): segments 40 of 40 with 456
  // false; verified 29 of 40 (0.72) with 48 false (precision 0.38); most false ones are the
  // scenario's human-shaped distractors, which the seed leaves to the thermal fusion.
  ASSERT_GT(sum.segments.truths, 8);
  const double verified_precision = double(sum.verified.tp) / std::max(1, sum.verified.tp + sum.verified.fp);
  const double segment_precision = double(sum.segments.tp) / std::max(1, sum.segments.tp + sum.segments.fp);
  EXPECT_GE(sum.segments.tp, 0.9 * sum.segments.truths);
  EXPECT_GE(sum.verified.tp, 0.55 * sum.verified.truths);
  EXPECT_GE(verified_precision, 0.25);
  EXPECT_GE(verified_precision, 3 * segment_precision);
}

// The registered detector: one frame through PeopleDetector, verified segments as detections.
TEST(StereoSegmentsSim, DetectorIsRegisteredAndReportsVerifiedSegments) {
  const SimDataset ds = open_dataset(write_sequence(962, 1));
  DetectorParams p;
  p.backend = create_backend(BackendKind::Cpu).backend;
  auto detector = PeopleDetector::create("stereo-segments", p);
  const Detections found = detector->detect(read_dataset_stereo_frame(ds, 0));
  EXPECT_EQ(found.floor_origin, FloorOrigin::Mount);
  EXPECT_FALSE(found.people.empty());
  for (const Detection& d : found.people) {
    EXPECT_EQ(d.method, "stereo-segments");
    EXPECT_GT(d.score, 0.5);
  }
  EXPECT_THROW(detector->detect(SensorFrame{}), Error);
}

}  // namespace
}  // namespace vkp
