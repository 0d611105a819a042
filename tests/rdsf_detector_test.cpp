// The RDSF detector's host parts (raster scan geometry, mean-shift) and the whole detector on
// both backends: same windows, scores within 1e-4, same detections within 1 mm.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include <vkpeople/io.hpp>
#include "engine/core/error.h"
#include "engine/rdsf/rdsf_detector.h"
#include "sim/synthetic_depth.h"
#include "equivalence_support.h"
#include "test_support.h"

namespace vkp {
namespace {

// PCL's floor for five_people.pcd (its sign flipped to ours: normal up, d = camera height).
const FloorPlane kFivePeopleFloor{{0.0103586, -0.997011, -0.0765573, 1.26614}};

TEST(RdsfMeanShift, SeparatesClustersABandwidthApartAndMergesCloseOnes) {
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> w;
  std::mt19937 rng(1);
  std::normal_distribution<double> jitter(0.0, 0.03);
  for (const double x : {0.0, 0.9}) {  // two people 0.9 m apart, shoulder to shoulder
    for (int i = 0; i < 20; ++i) {
      pts.emplace_back(x + jitter(rng), 1.0, 3.0 + jitter(rng));
      w.push_back(1.0);
    }
  }
  const auto modes = rdsf::mean_shift(pts, w, 0.3);
  ASSERT_EQ(modes.size(), 2u);
  for (const auto& m : modes) {
    EXPECT_EQ(m.members.size(), 20u);
    EXPECT_NEAR(std::min(std::abs(m.position.x()), std::abs(m.position.x() - 0.9)), 0.0, 0.05);
  }
  EXPECT_EQ(rdsf::mean_shift({{0, 0, 1}, {0.05, 0, 1}}, {1, 1}, 0.3).size(), 1u);
  // Two people 0.35 m apart stay two; a weak mode 0.2 m from the heavier one joins it.
  const auto close = rdsf::mean_shift({{0, 0, 3}, {0.35, 0, 3}, {-0.2, 0, 3}}, {5, 4, 0.5}, 0.3);
  ASSERT_EQ(close.size(), 2u);
  EXPECT_NEAR(close[0].position.x(), 0.0, 0.03);  // heaviest first (the weak vote pulls it 2 cm)
  EXPECT_EQ(close[0].members.size(), 2u);
  EXPECT_NEAR(close[1].position.x(), 0.35, 1e-9);
  EXPECT_TRUE(rdsf::mean_shift({}, {}, 0.3).empty());
}

TEST(RdsfDetector, RasterScanWindowsStandOnTheFloorAndScaleWithDistance) {
  const DepthFrame f = synthetic_depth_frame(640, 480, 2);
  const PinholeCamera camera(*f.camera);
  const FloorPlane level{{0, -1, 0, 1.2}};  // level camera 1.2 m up
  rdsf::Model m;
  const rdsf::Detector det(test::cpu_backend(), m);
  const auto windows = det.scan(f, camera, level);
  ASSERT_GT(windows.size(), 300u);
  for (const auto& w : windows) {
    EXPECT_NEAR(level.height_of(w.floor_point), 0.0, 1e-9);
    EXPECT_NEAR(level.height_of(w.center), 0.9, 1e-6);  // the model stores 1.8 m as a float
    EXPECT_GE(w.box.w, 16.0);
  }
  // A window 3 m ahead: 0.6 x 1.8 m at z = 3 m is 105 x 315 px, its foot on the floor's image row.
  const auto w3 = det.window_at(f, camera, level, {0, 1.2, 3.0});
  ASSERT_TRUE(w3.has_value());
  EXPECT_NEAR(w3->box.w, 0.6 * 525 / 3.0, 0.5);
  EXPECT_NEAR(w3->box.h, 1.8 * 525 / 3.0, 0.5);
  EXPECT_NEAR(w3->box.v + w3->box.h, 239.5 + 1.2 * 525 / 3.0, 0.5);
  EXPECT_FALSE(det.window_at(f, camera, level, {0, 1.2, -1.0}).has_value()) << "behind the camera";
}

TEST(RdsfDetector, OccludedFractionCountsTheNearerPixelsOfTheClassifiedPart) {
  DepthFrame f;
  f.width = 640;
  f.height = 480;
  f.camera = Intrinsics{525, 525, 319.5, 239.5, 640, 480};
  f.depth_m.assign(640 * 480, 6.0f);  // a wall behind the window
  const PinholeCamera camera(*f.camera);
  const FloorPlane level{{0, -1, 0, 1.2}};
  const rdsf::Detector det(test::cpu_backend(), rdsf::Model{});
  const auto w = det.window_at(f, camera, level, {0, 1.2, 4.0});
  ASSERT_TRUE(w.has_value());
  EXPECT_DOUBLE_EQ(det.occluded_fraction(f, *w), 0.0) << "the wall is behind the window";
  // Something 2 m away over the window's left half and no reading over its right quarter: two
  // thirds of the readings are hidden (holes count neither way).
  const int middle = static_cast<int>(w->box.u + w->box.w / 2), right = static_cast<int>(w->box.u + 0.75 * w->box.w);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      if (x < middle) f.depth_m[y * 640 + x] = 2.0f;
      if (x >= right) f.depth_m[y * 640 + x] = std::numeric_limits<float>::quiet_NaN();
    }
  EXPECT_NEAR(det.occluded_fraction(f, *w), 2.0 / 3.0, 0.03);
  // A nearer surface within the occlusion margin (0.3 m) does not hide the window.
  for (float& z : f.depth_m)
    if (z == 2.0f) z = 3.8f;
  EXPECT_DOUBLE_EQ(det.occluded_fraction(f, *w), 0.0);
  rdsf::DetectorOptions o;
  o.max_occluded = 1.5;
  EXPECT_THROW(rdsf::Detector(test::cpu_backend(), rdsf::Model{}, o), Error);
}

TEST(RdsfDetector, ReadsTheHistogramAtTheModelsStepUnlessTold) {
  rdsf::Model m;
  m.histogram_step = 3;
  EXPECT_EQ(rdsf::Detector(test::cpu_backend(), m).options().histogram_step, 3);
  rdsf::DetectorOptions o;
  o.histogram_step = 1;
  EXPECT_EQ(rdsf::Detector(test::cpu_backend(), m, o).options().histogram_step, 1);
  o.histogram_step = 9;
  EXPECT_THROW(rdsf::Detector(test::cpu_backend(), m, o), Error);
}

// Mostly positive values, so that many windows pass the threshold and the merge has work.
rdsf::Model random_model(uint64_t seed) {
  rdsf::Model m = test::random_rdsf_model(40, seed, -0.5f, 1.0f, false);
  m.threshold = 2.0f;
  return m;
}

TEST(RdsfDetectorEquivalence, FivePeopleSameWindowsScoresAndDetections) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthFrame f = load_depth_frame(pcd.string(), std::nullopt);
  const PinholeCamera camera(*f.camera);
  const rdsf::Model m = random_model(3);
  rdsf::Detector cpu(test::cpu_backend(), m), gpu(*vulkan, m);
  const auto a = cpu.detect(f, camera, kFivePeopleFloor);
  const auto b = gpu.detect(f, camera, kFivePeopleFloor);
  ASSERT_EQ(a.windows.size(), b.windows.size());
  ASSERT_GT(a.windows.size(), 300u);  // 437 pass the depth-support test (of 3,280 on the grid)
  for (size_t i = 0; i < a.scores.size(); ++i) {
    ASSERT_NEAR(a.scores[i].score, b.scores[i].score, 1e-4) << "window " << i;
    ASSERT_EQ(a.scores[i].evaluated, b.scores[i].evaluated) << "window " << i;
  }
  ASSERT_EQ(a.detections.size(), b.detections.size());
  for (size_t i = 0; i < a.detections.size(); ++i)
    EXPECT_LT((a.detections[i].center - b.detections[i].center).norm(), 1e-3) << "detection " << i;
}

}  // namespace
}  // namespace vkp
