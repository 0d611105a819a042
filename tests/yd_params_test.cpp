// Seed 002's body constraints (eqs. 4-7), the row limit of eq. 8 for level and pitched rigs, and
// the per-bin tables of the Y-D plane kernels, against numbers worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/stereo/yd_params.h"
#include "engine/kernels/yd_plane_layout.h"
#include "yd_test_inputs.h"

namespace vkp {
namespace {

// Table 2 with the assumed 90 mm baseline: f = 31887 / 90 = 354.3 px.
TEST(YdParams, SeedDefaultsReproduceTable2) {
  const YdParams p = seed002_yd_params();
  EXPECT_NEAR(p.k1(), 31.887, 1e-12);
  EXPECT_NEAR(p.fx, 354.3, 1e-9);
  EXPECT_NEAR(p.rig_height_m(), 1.375, 1e-12);
  EXPECT_DOUBLE_EQ(p.height_limit_m, 2.1);
  EXPECT_DOUBLE_EQ(p.thickness_m, 0.18);
  EXPECT_DOUBLE_EQ(p.width_m, 0.46);
}

TEST(YdParams, DepthThicknessAndWidthAtSixteenPixels) {
  const YdParams p = seed002_yd_params();
  EXPECT_NEAR(p.depth_m(16), 31.887 / 16, 1e-12);                 // eq. 4: 1.993 m
  const DisparityRange r = p.thickness_range(16);                   // eq. 6 with 2 k1 = 63.774, dh d = 2.88
  EXPECT_NEAR(r.lo, 1020.384 / 66.654, 1e-9);                       // 15.3087
  EXPECT_NEAR(r.hi, 1020.384 / 60.894, 1e-9);                       // 16.7567
  EXPECT_NEAR(p.body_width_px(16), 0.46 * 16 / 0.09, 1e-9);         // eq. 7: 81.78 px
  // The range is the disparity of the body's back and front faces: x_v +- dh / 2.
  EXPECT_NEAR(p.depth_m(r.lo), p.depth_m(16) + 0.09, 1e-12);
  EXPECT_NEAR(p.depth_m(r.hi), p.depth_m(16) - 0.09, 1e-12);
}

TEST(YdParams, LevelRowLimitIsEquationFive) {
  const YdParams p = seed002_yd_params();
  // z_h(d) = z_c - (HL - HR) d / B: 120 - 0.725 * 8 / 0.09 = 55.56 at 4 m; above the image at 2 m.
  EXPECT_NEAR(p.row_limit(8), 120 - 0.725 * 8 / 0.09, 1e-9);
  EXPECT_NEAR(p.row_limit(16), -8.888888888888886, 1e-9);
}

// A camera pitched down by 10 degrees: the row limit is where a point at that disparity is HL
// above the floor, checked through the floor plane itself.
TEST(YdParams, PitchedRowLimitPutsThePointAtTheHeightLimit) {
  const double t = 10 * M_PI / 180;
  Pose cam;  // columns: camera right, down, forward in world (z up), camera 1.3 m up
  cam.rotation.col(0) = Eigen::Vector3d(0, -1, 0);
  cam.rotation.col(1) = Eigen::Vector3d(-std::sin(t), 0, -std::cos(t));
  cam.rotation.col(2) = Eigen::Vector3d(std::cos(t), 0, -std::sin(t));
  cam.translation = {0, 0, 1.3};
  const FloorPlane floor = floor_from_camera_to_world(cam);
  EXPECT_NEAR(floor.tilt_deg(), 10, 1e-9);
  EXPECT_NEAR(floor.camera_height(), 1.3, 1e-12);

  StereoRig rig;
  rig.left = PinholeCamera(Intrinsics{500, 480, 320, 250, 640, 480});
  rig.baseline_m = 0.12;
  const YdParams p = yd_params_from_rig(rig, floor);
  for (double d : {6.0, 12.0, 30.0}) {
    const double x = p.depth_m(d), z = p.row_limit(d);
    const Eigen::Vector3d point(0, (z - 250) * x / 480, x);
    EXPECT_NEAR(floor.height_of(point), 2.1, 1e-9) << d;
    // One row lower is lower than HL: rows z >= z_h count.
    EXPECT_LT(floor.height_of({0, (z + 1 - 250) * x / 480, x}), 2.1);
  }
}

// The camera file's camera_to_world gives the floor that the simulator writes into truth.json.
TEST(YdParams, FloorFromCameraToWorldMatchesTheSimulatorsTruth) {
  const SimDataset& ds = test::robot_thermal_dataset();
  ASSERT_TRUE(ds.camera.camera_to_world.has_value() && ds.truth.ground_plane.has_value());
  const FloorPlane floor = floor_from_camera_to_world(*ds.camera.camera_to_world);
  EXPECT_LT((floor.coeffs - ds.truth.ground_plane->coeffs).cwiseAbs().maxCoeff(), 1e-6);
  const YdParams p = yd_params_from_rig(*ds.camera.stereo, floor);
  EXPECT_NEAR(p.rig_height_m(), 1.375, 0.1 + 1e-9);  // the scenario's 1.275-1.475 m
  EXPECT_NEAR(p.k1(), 531.4 * 0.12, 1e-9);
}

TEST(YdParams, RejectsBadRigs) {
  YdParams p = seed002_yd_params();
  p.baseline_m = 0;
  EXPECT_THROW(p.validate(), Error);
  p = seed002_yd_params();
  p.floor.coeffs = {0, 0, 1, 1};  // looking straight down: the Y-D plane has no meaning
  EXPECT_THROW(p.validate(), Error);
}

TEST(YdPlaneLayout, BinsRoundToTheNearestQuarterPixel) {
  const YdPlaneShape s = yd_plane_shape(640, 64, 4);
  EXPECT_EQ(s.bins, 257);
  EXPECT_EQ(s.shift(), 2);
  EXPECT_EQ(s.bin_of_value(16 * 16), 64);  // 16 px
  EXPECT_EQ(s.bin_of_value(16 * 16 + 1), 64);
  EXPECT_EQ(s.bin_of_value(16 * 16 + 2), 65);  // 16.125 px: ties go up
  EXPECT_EQ(s.bin_of_value(1), 0);
  EXPECT_EQ(yd_plane_shape(8, 4, 16).bin_of_value(37), 37);
  EXPECT_THROW(yd_plane_shape(640, 64, 3), Error);
  EXPECT_THROW(yd_plane_shape(0, 64, 4), Error);
}

TEST(YdPlaneLayout, RowLimitsAreCeiledAndClamped) {
  const YdParams p = seed002_yd_params();
  const YdPlaneShape s = yd_plane_shape(320, 20, 1);
  const auto limits = yd_row_limits(p, s);
  EXPECT_EQ(limits[0], 240);  // bin 0 never counts
  EXPECT_EQ(limits[8], 56);   // ceil(55.56)
  EXPECT_EQ(limits[16], 0);   // -8.9: every row
}

TEST(YdPlaneLayout, TapsFollowEquationsTwelveToSixteen) {
  const YdParams p = seed002_yd_params();
  const YdPlaneShape s = yd_plane_shape(320, 20, 4);
  const ScaleAdaptiveTaps t = scale_adaptive_taps(p, s);
  const int b = 64;  // 16 px: d+ - d = 3.027 bins, d - d- = 2.765 bins (quarter pixels)
  const uint32_t* h = &t.words[b * 4];
  EXPECT_EQ(static_cast<int32_t>(h[0]), -2);
  EXPECT_EQ(static_cast<int32_t>(h[1]), 3);
  EXPECT_EQ(static_cast<int32_t>(h[2]), 20);  // floor(81.78 / 4)
  EXPECT_FLOAT_EQ(t.depth_weight(b, 0), 1.0f);
  EXPECT_NEAR(t.depth_weight(b, 1), 0.7388839836976735, 1e-7);   // sigma_d+ = 3.027 / (2 sqrt(ln 2)) = 1.818
  EXPECT_NEAR(t.depth_weight(b, -2), 0.2345037588418007, 1e-7);  // sigma_d- = 2.765 / (2 sqrt(ln 2))
  EXPECT_EQ(t.depth_weight(b, 4), 0.0f);
  EXPECT_NEAR(t.column_weight(b, 10), 0.5151290017222117, 1e-7);  // sigma_y = 81.78 / (8 sqrt(ln 2)) = 12.28
  EXPECT_EQ(t.column_weight(b, -10), t.column_weight(b, 10));
  EXPECT_EQ(t.column_weight(b, 21), 0.0f);
  // Bin 0 (d = 0): only the centre tap.
  EXPECT_EQ(t.words[0], 0u);
  EXPECT_EQ(t.words[1], 0u);
  EXPECT_EQ(t.words[2], 0u);
  // The header of the last bin points inside the table.
  const uint32_t* last = &t.words[(s.bins - 1) * 4];
  EXPECT_EQ(static_cast<int32_t>(last[1]), 0);  // nothing beyond the last bin
  EXPECT_LE(last[3] + (last[1] - last[0] + 1) + 2 * last[2] + 1, t.words.size());
}

}  // namespace
}  // namespace vkp
