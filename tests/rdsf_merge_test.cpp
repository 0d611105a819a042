// The pieces around the RDSF mean-shift: where a positive window votes (the depth measured in it)
// and the detection threshold the trainer sets from matched full-frame detections.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "train/rdsf/detection_threshold.h"
#include "engine/rdsf/vote_position.h"

namespace vkp::rdsf {
namespace {

const FloorPlane kTilted{{0, -std::cos(0.3), -std::sin(0.3), 1.5}};  // 1.5 m up, looking 17° down

TEST(RdsfVote, FloorPointAtDepthGivesThatDepthAtTheLift) {
  const Eigen::Vector3d on_floor = kTilted.project(Eigen::Vector3d(0.4, 0.5, 3.0));
  for (const double z : {2.0, 3.5, 5.0}) {
    const Eigen::Vector3d p = floor_point_at_depth(kTilted, on_floor, 1.26, z);
    EXPECT_NEAR(kTilted.height_of(p), 0.0, 1e-9) << z;                        // still on the floor
    EXPECT_NEAR((p + 1.26 * kTilted.normal()).z(), z, 1e-9) << z;             // at the asked depth
    const Eigen::Vector3d foot = -kTilted.camera_height() * kTilted.normal();  // on the same floor ray
    EXPECT_NEAR((p - foot).normalized().dot((on_floor - foot).normalized()), 1.0, 1e-9) << z;
  }
}

TEST(RdsfVote, MeasuredDepthIsTheMedianOfTheMiddleStripNearTheWindow) {
  DepthFrame f;
  f.width = 90;
  f.height = 100;
  f.depth_m.assign(90 * 100, 6.0f);  // far wall: outside the 1 m search
  for (int y = 0; y < 100; ++y)
    for (int x = 30; x < 60; ++x) f.depth_m[y * 90 + x] = x < 45 ? 3.0f : 3.2f;  // a body in the middle third
  f.depth_m[10 * 90 + 40] = std::numeric_limits<float>::quiet_NaN();
  const auto z = measured_depth(f, {0, 0, 90, 100}, 0.6, 3.4);
  ASSERT_TRUE(z.has_value());
  EXPECT_TRUE(*z == 3.0f || *z == 3.2f);
  EXPECT_FALSE(measured_depth(f, {0, 0, 90, 100}, 0.6, 8.5).has_value()) << "nothing within 1 m of 8.5 m";
}

TEST(RdsfDetectionThreshold, GreedyMatchingAndTheF1BestThreshold) {
  const FloorPlane level{{0, -1, 0, 1.0}};
  std::vector<TruthOnFloor> people = {{{0, 1, 3}, true}, {{1, 1, 3}, true}, {{-1, 1, 3}, false}};
  auto det = [](double x, float score) {
    Detection d;
    d.center = {x, 0.1, 3.0};
    d.score = score;
    return d;
  };
  MatchedScores s;
  // 0.1 m from person 0 (twice: the weaker is false), on the don't-care person (ignored), far (false).
  match_detections({det(0.1, 5), det(0.0, 2), det(-1.0, 4), det(3.0, 1), det(1.05, 3)}, level, people, 0.3, s);
  EXPECT_EQ(s.people, 2);
  EXPECT_EQ(s.true_positive, (std::vector<float>{5, 3}));
  EXPECT_EQ(s.false_positive, (std::vector<float>{2, 1}));
  // Keeping scores above 2 (5 and 3): both people, no false one, F1 = 1.
  const DetectionPoint p = best_f1_point(s);
  EXPECT_FLOAT_EQ(p.threshold, 2.0f);
  EXPECT_DOUBLE_EQ(p.f1, 1.0);
  EXPECT_DOUBLE_EQ(p.precision, 1.0);
  EXPECT_DOUBLE_EQ(p.recall, 1.0);
}

}  // namespace
}  // namespace vkp::rdsf
