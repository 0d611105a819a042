// Seed 002's fusion (eqs. 64-66) on hand-made segments seen by the robot-thermal rig: a warm
// person is kept, a cold mannequin of the same shape is not, a small warm box covers too little of
// a person's area, and a segment outside the thermal view covers nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/stereo_thermal/thermal_fusion.h"

namespace vkp {
namespace {

using fusion::FusionEvidence;
using fusion::SegmentPixel;

struct Rig {
  StereoRig stereo{PinholeCamera(Intrinsics{531.4, 531.4, 319.5, 239.5, 640, 480}), 0.12};
  ThermalCamera thermal{PinholeCamera(Intrinsics{343.1, 343.1, 159.5, 119.5, 320, 240}),
                        Pose{Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.06, 0.07, 0)}};
};

// The left-view pixels of a flat w x h (m) board centred at (x, y) m, depth z m.
std::vector<SegmentPixel> board(const Rig& r, double x, double y, double z, double w, double h) {
  const Intrinsics& k = r.stereo.left.intrinsics();
  const float d = static_cast<float>(r.stereo.disparity_from_depth(z));
  std::vector<SegmentPixel> px;
  for (int v = static_cast<int>(k.cy + k.fy * (y - h / 2) / z); v <= static_cast<int>(k.cy + k.fy * (y + h / 2) / z); ++v)
    for (int u = static_cast<int>(k.cx + k.fx * (x - w / 2) / z); u <= static_cast<int>(k.cx + k.fx * (x + w / 2) / z); ++u)
      if (u >= 0 && v >= 0 && u < k.width && v < k.height) px.push_back({u, v, d});
  return px;
}

std::vector<float> filtered(float value) { return std::vector<float>(320 * 240, value); }

TEST(ThermalFusion, AWarmPersonIsKeptAndAColdMannequinIsNot) {
  const Rig r;
  const auto person = board(r, 0, 0, 3.0, 0.46, 1.7);
  const fusion::FusionParams p;
  const FusionEvidence warm = fuse_segment(person, r.stereo, r.thermal, filtered(255), p);
  EXPECT_TRUE(warm.kept);
  EXPECT_NEAR(warm.depth_m, 3.0, 1e-4);  // the disparity is a float
  // S_t = (f / x_t)^2 S_b; S_p is the board's image in the thermal camera.
  EXPECT_NEAR(warm.st, std::pow(343.1 / warm.depth_m, 2) * p.person_area_m2, 1e-6);
  EXPECT_NEAR(warm.sp, std::pow(343.1 / 3.0, 2) * 0.46 * 1.7, 0.08 * warm.sp);
  EXPECT_EQ(warm.sf, warm.sp);
  const FusionEvidence cold = fuse_segment(person, r.stereo, r.thermal, filtered(40), p);
  EXPECT_FALSE(cold.kept);
  EXPECT_EQ(cold.sf, 0);
  EXPECT_EQ(cold.sp, warm.sp);
}

TEST(ThermalFusion, OnlyTheWarmPartCountsAsThermalFeature) {
  const Rig r;
  const auto person = board(r, 0, 0, 2.5, 0.46, 1.7);
  std::vector<float> img = filtered(0);
  for (int v = 0; v < 120; ++v)  // the upper half of the thermal image is warm
    for (int u = 0; u < 320; ++u) img[v * 320 + u] = 200;
  const FusionEvidence e = fuse_segment(person, r.stereo, r.thermal, img, {});
  EXPECT_GT(e.warmth(), 0.35);
  EXPECT_LT(e.warmth(), 0.65);
  fusion::FusionParams strict;
  strict.eta2 = 0.7;
  EXPECT_FALSE(fuse_segment(person, r.stereo, r.thermal, img, strict).kept);
  EXPECT_TRUE(fuse_segment(person, r.stereo, r.thermal, img, {}).kept);
}

TEST(ThermalFusion, ASmallWarmBoxCoversTooLittleOfAPersonsArea) {
  const Rig r;
  const FusionEvidence box = fuse_segment(board(r, 0.2, 0.3, 3.0, 0.4, 0.3), r.stereo, r.thermal, filtered(255), {});
  EXPECT_NEAR(box.coverage(), 0.4 * 0.3 / 0.55, 0.05);
  EXPECT_FALSE(box.kept);
}

TEST(ThermalFusion, ASegmentOutsideTheThermalViewCoversNothing) {
  const Rig r;
  // Far to the side: inside the left view (65 degrees across), outside the thermal one (50).
  const FusionEvidence e = fuse_segment(board(r, 1.75, 0, 3.0, 0.3, 1.0), r.stereo, r.thermal, filtered(255), {});
  EXPECT_EQ(e.sp, 0);
  EXPECT_FALSE(e.kept);
  EXPECT_THROW(fuse_segment(board(r, 0, 0, 3, 0.4, 1), r.stereo, r.thermal, std::vector<float>(10), {}), Error);
}

}  // namespace
}  // namespace vkp
