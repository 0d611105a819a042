// Truth of recorded frames (hand-drawn boxes, real_depth_dev's format): reading it, the matching
// rule its SOURCES.md states, truncated persons as don't care, and the frame list that `detect`
// reads from the same file.
#include <gtest/gtest.h>

#include <vkpeople/io.hpp>
#include "engine/core/error.h"
#include "eval/evaluation.h"
#include "engine/io/file_io.h"
#include "eval/recorded_truth.h"
#include "test_support.h"

namespace vkp {
namespace {

const char* kTwoFrames = R"({"frames": [
  {"name": "a", "depth": "a/depth.png", "camera": "a/camera.yml",
   "persons": [{"box": [100, 50, 60, 300], "center_depth_m": 3.0, "truncated": false},
               {"box": [600, 60, 40, 280], "center_depth_m": 2.0, "truncated": true}]},
  {"name": "empty", "depth": "e/depth.png", "camera": "e/camera.yml", "persons": []}]})";

Detection pred(double u, double v, double w, double h, double z) {
  Detection d;
  d.box = {u, v, w, h};
  d.center = {0, 0, z};
  d.score = 1;
  return d;
}

Evaluation score(const std::vector<Detection>& frame0, const std::vector<Detection>& frame1 = {}) {
  const DetectionsFile truth = parse_recorded_truth(kTwoFrames, "T.json");
  DetectionsFile p;
  p.frames = {{0, "a", frame0}, {1, "empty", frame1}};
  EvalOptions o;
  o.rule = MatchRule::recorded();
  o.min_visible = 0.5;
  return evaluate(truth, p, o, {"T.json", "P.json"});
}

TEST(RecordedTruth, ReadsFramesInListOrderWithTruncatedPersonsInvisible) {
  EXPECT_TRUE(is_recorded_truth(kTwoFrames));
  EXPECT_FALSE(is_recorded_truth(R"({"frames": [{"frame": 0, "detections": []}]})")) << "a detections file";
  const DetectionsFile t = parse_recorded_truth(kTwoFrames, "T.json");
  ASSERT_EQ(t.frames.size(), 2u);
  EXPECT_EQ(t.frames[1].frame, 1);
  EXPECT_EQ(t.frames[0].source, "a");
  ASSERT_EQ(t.frames[0].detections.size(), 2u);
  EXPECT_EQ(*t.frames[0].detections[0].visible, 1.0);
  EXPECT_EQ(*t.frames[0].detections[1].visible, 0.0);
  EXPECT_EQ(t.frames[0].detections[0].center.z(), 3.0);
}

TEST(RecordedTruth, BadPersonIsNamed) {
  try {
    parse_recorded_truth(R"({"frames": [{"persons": [{"box": [1, 2, 3], "center_depth_m": 1}]}]})", "T.json");
    FAIL() << "accepted a box of three numbers";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("T.json: frames[0].persons[0]: \"box\""), std::string::npos) << e.what();
  }
}

// A "name" or "truncated" of the wrong type once escaped as nlohmann's type_error, which the
// command line printed as an internal error without the file.
TEST(RecordedTruth, KeysOfTheWrongTypeAreNamedWithTheFile) {
  const auto path = test::fuzz_regression("detections_fuzz", "regression-recorded-truth-name-is-a-number.json");
  const std::string text = read_file_bytes(path.string());
  ASSERT_TRUE(is_recorded_truth(text));
  test::expect_file_error([&] { parse_recorded_truth(text, path.string()); }, path, "frames[0]: \"name\" must be a string");
  test::expect_file_error(
      [&] {
        parse_recorded_truth(R"({"frames": [{"persons": [{"box": [1, 2, 3, 4], "center_depth_m": 1, "truncated": "yes"}]}]})",
                             "T.json");
      },
      "T.json", "persons[0]: \"truncated\" must be true or false");
}

TEST(RecordedTruth, MatchesByOverlapOrByColumnAndDepth) {
  // The standing window is taller than the box of the pixels with a reading: IoU 0.3 or more.
  EXPECT_EQ(score({pred(95, 20, 70, 400, 5.0)}).tp, 1) << "IoU 0.64 matches whatever the depth";
  // A narrow box whose centre column lies inside and whose depth agrees within 0.5 m.
  EXPECT_EQ(score({pred(120, 0, 20, 100, 3.4)}).tp, 1);
  EXPECT_EQ(score({pred(120, 0, 20, 100, 3.6)}).fp, 1) << "0.6 m behind the person";
  EXPECT_EQ(score({pred(170, 50, 60, 300, 3.0)}).fp, 1) << "beside the person";
}

TEST(RecordedTruth, TruncatedPersonsCountNeitherWay) {
  const Evaluation hit = score({pred(600, 60, 40, 280, 2.0)});
  EXPECT_EQ(hit.tp, 0);
  EXPECT_EQ(hit.fp, 0);
  EXPECT_EQ(hit.ignored, 1);
  EXPECT_EQ(hit.fn, 1) << "the untruncated person was missed";
  EXPECT_EQ(hit.truths, 1);
  EXPECT_EQ(hit.dont_care, 1);
  EXPECT_EQ(score({}, {pred(10, 10, 50, 200, 2)}).fp, 1) << "a detection in the person-free frame";
}

TEST(RecordedTruth, TheFrameListOfRealDepthDevLoadsEveryFrameWithItsCamera) {
  VKP_REQUIRE_DATA(truth, "real_depth_dev/truth.json");
  const FrameSource source(truth.string(), std::nullopt);
  ASSERT_EQ(source.size(), 7u);
  EXPECT_EQ(source.name(0), "uc3m_height01");
  const SensorFrame f = source.load_frame(6);
  ASSERT_TRUE(f.depth.has_value());
  EXPECT_EQ(f.depth->width, 640);
  EXPECT_EQ(f.camera.depth.intrinsics().fx, 525.0);
  const DetectionsFile t = parse_recorded_truth(read_file_bytes(truth.string()), truth.string());
  int persons = 0, truncated = 0;
  for (const auto& fr : t.frames)
    for (const auto& d : fr.detections) ++persons, truncated += *d.visible == 0 ? 1 : 0;
  EXPECT_EQ(persons, 8);
  EXPECT_EQ(truncated, 2);
  EXPECT_TRUE(t.frames[6].detections.empty()) << "the robot frame has no person";
}

}  // namespace
}  // namespace vkp
