// Seed 002's stereo–thermal calibration (engine/geometry/stereo_thermal_calibration.h): exact
// recovery without noise, the accuracy on the robot-thermal rig with a marker board's noise, with
// and without a principal point, the sign and handedness of the rotation, bad inputs, and the
// correspondences file.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vkpeople/error.hpp>
#include <vkpeople/geometry.hpp>
#include "engine/geometry/stereo_thermal_calibration.h"
#include "engine/io/thermal_points_csv.h"
#include "sim/calibration_board.h"
#include "tests/test_support.h"

namespace vkp {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

constexpr double kDeg = M_PI / 180;

// The robot-thermal rig of sim/scenarios.cpp: stereo f = 531.4 px, B = 12 cm at 640x480; a
// 320x240 thermal core with a 50° field of view 6 cm right of and 7 cm above the left camera, its
// axis turned by up to 1.5° about y and x (here 1.2° and -0.8°).
CameraSetup robot_thermal_rig() {
  CameraSetup s;
  s.depth = PinholeCamera(Intrinsics{531.4, 531.4, 319.5, 239.5, 640, 480});
  s.stereo = StereoRig{s.depth, 0.12};
  const double f = 160.0 / std::tan(25.0 * kDeg);
  Pose to_thermal;
  to_thermal.rotation =
      (Eigen::AngleAxisd(1.2 * kDeg, Vec3::UnitY()) * Eigen::AngleAxisd(-0.8 * kDeg, Vec3::UnitX())).toRotationMatrix();
  to_thermal.translation = {-0.06, 0.07, 0.0};
  s.thermal = ThermalCamera{PinholeCamera(Intrinsics{f, f, 159.5, 119.5, 320, 240}), to_thermal};
  return s;
}

std::vector<ThermalCorrespondence> board_points(const CameraSetup& rig, double stereo_sigma, double thermal_sigma,
                                                uint64_t seed = 7) {
  sim::CalibrationBoardParams p;
  p.stereo_sigma_px = stereo_sigma;
  p.thermal_sigma_px = thermal_sigma;
  return sim::board_correspondences(rig, p, seed);
}

double rotation_error_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle() / kDeg;
}

struct Errors {
  double rotation_deg, translation_m, focal_rel, pp_px;
};

Errors errors(const ThermalRegistration& r, const ThermalCamera& truth) {
  const Intrinsics& k = truth.camera.intrinsics();
  return {rotation_error_deg(r.to_thermal.rotation, truth.to_thermal.rotation),
          (r.to_thermal.translation - truth.to_thermal.translation).norm(), std::abs(r.focal / k.fx - 1),
          (r.principal_point - Vec2(k.cx, k.cy)).norm()};
}

void print(const char* what, const Errors& e, double rms) {
  std::printf("  %-28s rotation %.4f deg, translation %.2f mm, focal %.3f%%, principal point %.2f px, rms %.3f px\n",
              what, e.rotation_deg, 1000 * e.translation_m, 100 * e.focal_rel, e.pp_px, rms);
}

void expect_error(const std::function<void()>& run, const std::string& part) {
  try {
    run();
    ADD_FAILURE() << "accepted; expected an error with '" << part << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(StereoThermalCalibration, BoardCoversTheThermalImage) {
  const CameraSetup rig = robot_thermal_rig();
  const auto points = board_points(rig, 0, 0);
  ASSERT_GE(points.size(), 150u);
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9, z0 = 1e9, z1 = 0;
  for (const auto& c : points) {
    u0 = std::min(u0, c.pixel.x()), u1 = std::max(u1, c.pixel.x());
    v0 = std::min(v0, c.pixel.y()), v1 = std::max(v1, c.pixel.y());
    z0 = std::min(z0, c.stereo.z()), z1 = std::max(z1, c.stereo.z());
  }
  EXPECT_LT(u0, 60);
  EXPECT_GT(u1, 260);
  EXPECT_LT(v0, 50);
  EXPECT_GT(v1, 190);
  EXPECT_LT(z0, 2.0);
  EXPECT_GT(z1, 3.5);
}

TEST(StereoThermalCalibration, ExactCorrespondencesGiveExactRegistration) {
  const CameraSetup rig = robot_thermal_rig();
  const auto points = board_points(rig, 0, 0);
  const Intrinsics& k = rig.thermal->camera.intrinsics();
  const ThermalRegistration linear = calibrate_stereo_thermal_linear(points, {k.cx, k.cy});
  const Errors e = errors(linear, *rig.thermal);
  EXPECT_LT(e.rotation_deg, 1e-6);
  EXPECT_LT(e.translation_m, 1e-6);
  EXPECT_LT(e.focal_rel, 1e-6);
  EXPECT_LT(linear.rms_px, 1e-6);
  const StereoThermalCalibration c = calibrate_stereo_thermal(points, std::nullopt);
  const Errors free = errors(c.refined, *rig.thermal);
  EXPECT_LT(free.rotation_deg, 1e-6);
  EXPECT_LT(free.translation_m, 1e-6);
  EXPECT_LT(free.focal_rel, 1e-6);
  EXPECT_LT(free.pp_px, 1e-6);
  EXPECT_NEAR(estimate_thermal_principal_point(points).x(), k.cx, 1e-6);
}

TEST(StereoThermalCalibration, RecoversTheRigFromNoisyMarkers) {
  const CameraSetup rig = robot_thermal_rig();
  const Intrinsics& k = rig.thermal->camera.intrinsics();
  std::printf("stereo σ 0.15 px per view, thermal σ 0.3 px, 12 board poses of 4x5 markers at 1.5-4 m:\n");
  for (uint64_t seed : {7u, 8u, 9u}) {
    const auto points = board_points(rig, 0.15, 0.3, seed);
    const StereoThermalCalibration c = calibrate_stereo_thermal(points, Vec2(k.cx, k.cy));
    const Errors linear = errors(c.linear, *rig.thermal), refined = errors(c.refined, *rig.thermal);
    std::printf(" seed %llu, %zu points\n", static_cast<unsigned long long>(seed), points.size());
    print("linear (seed's eqs. 50-63)", linear, c.linear.rms_px);
    print("refined", refined, c.refined.rms_px);
    EXPECT_LT(refined.rotation_deg, 0.5);
    EXPECT_LT(refined.translation_m, 0.01);
    EXPECT_LT(refined.focal_rel, 0.01);
    EXPECT_LE(c.refined.rms_px, c.linear.rms_px);
    EXPECT_LT(c.refined.rms_px, 1.0);
    // The seed's algebraic fit, its rows orthonormalised afterwards: close, not optimal.
    EXPECT_LT(linear.rotation_deg, 0.5);
    EXPECT_LT(linear.translation_m, 0.02);
    EXPECT_LT(linear.focal_rel, 0.01);
  }
}

TEST(StereoThermalCalibration, WithoutPrincipalPointEstimatesIt) {
  const CameraSetup rig = robot_thermal_rig();
  const auto points = board_points(rig, 0.15, 0.3);
  const StereoThermalCalibration c = calibrate_stereo_thermal(points, std::nullopt);
  EXPECT_FALSE(c.principal_point_given);
  const Errors linear = errors(c.linear, *rig.thermal), refined = errors(c.refined, *rig.thermal);
  std::printf("without a principal point:\n");
  print("linear (DLT principal point)", linear, c.linear.rms_px);
  print("refined (principal point too)", refined, c.refined.rms_px);
  EXPECT_LT(refined.rotation_deg, 0.5);
  EXPECT_LT(refined.translation_m, 0.01);
  EXPECT_LT(refined.focal_rel, 0.01);
  EXPECT_LT(refined.pp_px, 5.0);
  EXPECT_LT(linear.pp_px, 10.0);
}

// The seed's h and -h fit G alike; the solver must pick the one with f > 0 and a proper rotation
// for any orientation, not only for the rig's near-identity one.
TEST(StereoThermalCalibration, SignAndHandednessForLargeRotations) {
  CameraSetup rig = robot_thermal_rig();
  const Pose original = rig.thermal->to_thermal;
  for (const double roll_deg : {0.0, 90.0, 180.0, -150.0}) {
    rig.thermal->to_thermal.rotation =
        Eigen::AngleAxisd(roll_deg * kDeg, Vec3::UnitZ()).toRotationMatrix() * original.rotation;
    // The board is placed through the thermal camera, so it stays in view whatever the roll.
    const auto points = board_points(rig, 0, 0);
    const Intrinsics& k = rig.thermal->camera.intrinsics();
    const ThermalRegistration r = calibrate_stereo_thermal_linear(points, {k.cx, k.cy});
    EXPECT_NEAR(r.to_thermal.rotation.determinant(), 1.0, 1e-12) << roll_deg;
    EXPECT_GT(r.focal, 0) << roll_deg;
    EXPECT_LT(rotation_error_deg(r.to_thermal.rotation, rig.thermal->to_thermal.rotation), 1e-6) << roll_deg;
  }
}

TEST(StereoThermalCalibration, RefinementFromAPerturbedStart) {
  const CameraSetup rig = robot_thermal_rig();
  const auto points = board_points(rig, 0, 0);
  ThermalRegistration start;
  start.to_thermal.rotation = Eigen::AngleAxisd(3 * kDeg, Vec3(1, 2, 3).normalized()) * rig.thermal->to_thermal.rotation;
  start.to_thermal.translation = rig.thermal->to_thermal.translation + Vec3(0.03, -0.02, 0.05);
  start.focal = 1.05 * rig.thermal->camera.intrinsics().fx;
  start.principal_point = {165, 112};
  const ThermalRegistration r = refine_stereo_thermal(points, start, true);
  const Errors e = errors(r, *rig.thermal);
  EXPECT_LT(e.rotation_deg, 1e-6);
  EXPECT_LT(e.translation_m, 1e-6);
  EXPECT_LT(e.pp_px, 1e-5);
  EXPECT_LT(r.rms_px, 1e-6);
}

TEST(StereoThermalCalibration, RefusesBadInput) {
  const CameraSetup rig = robot_thermal_rig();
  const auto points = board_points(rig, 0, 0);
  const Vec2 pp(159.5, 119.5);
  expect_error([&] { calibrate_stereo_thermal_linear({points.begin(), points.begin() + 7}, pp); },
               "7 correspondences, at least 8 needed");
  auto behind = points;
  behind[3].stereo.z() = -1;
  expect_error([&] { calibrate_stereo_thermal_linear(behind, pp); }, "correspondence 4 is behind the stereo camera");
  auto nan = points;
  nan[5].pixel.x() = std::nan("");
  expect_error([&] { calibrate_stereo_thermal(nan, std::nullopt); }, "correspondence 6 has a value that is not finite");
  // One board pose: every marker in one plane.
  sim::CalibrationBoardParams one;
  one.poses = 1;
  one.stereo_sigma_px = one.thermal_sigma_px = 0;
  const auto flat = sim::board_correspondences(rig, one, 3);
  ASSERT_GE(flat.size(), 8u);
  expect_error([&] { calibrate_stereo_thermal(flat, std::nullopt); }, "degenerate input: the points lie in one plane");
  expect_error([&] { calibrate_stereo_thermal_linear(flat, pp); }, "degenerate");
  // The thermal image mirrored left to right: no rotation explains it.
  auto mirrored = points;
  for (auto& c : mirrored) c.pixel.x() = 319 - c.pixel.x();
  expect_error([&] { calibrate_stereo_thermal_linear(mirrored, pp); }, "behind the thermal camera");
}

TEST(ThermalPointsCsv, RoundTripsExactly) {
  const auto points = board_points(robot_thermal_rig(), 0.15, 0.3);
  const auto back = parse_thermal_points_csv(thermal_points_csv(points), "p.csv");
  ASSERT_EQ(back.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(back[i].stereo, points[i].stereo);
    EXPECT_EQ(back[i].pixel, points[i].pixel);
  }
}

TEST(ThermalPointsCsv, AcceptsSpacesCrlfAndBlankLines) {
  const auto p = parse_thermal_points_csv(" x , y,z ,u,v \r\n1, 2 ,3,+4.5,-5e1\r\n\r\n  \n0.5,0,2,1,1", "p.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].stereo, Vec3(1, 2, 3));
  EXPECT_EQ(p[0].pixel, Vec2(4.5, -50));
  EXPECT_EQ(p[1].stereo, Vec3(0.5, 0, 2));
}

TEST(ThermalPointsCsv, ErrorsNameTheFileAndLine) {
  const struct {
    std::string text, part;
  } cases[] = {
      {"", "p.csv: empty"},
      {"x,y,z,u\n1,2,3,4\n", "p.csv: line 1: the header must be x,y,z,u,v"},
      {"u,v,x,y,z\n", "p.csv: line 1: the header must be x,y,z,u,v"},
      {"x,y,z,u,v\n1,2,3,4,5\n1,2,3,4\n", "p.csv: line 3: expected 5 comma-separated numbers x,y,z,u,v, found 4"},
      {"x,y,z,u,v\n1,2,3,4,5,6\n", "p.csv: line 2: expected 5"},
      {"x,y,z,u,v\n\n1,2,three,4,5\n", "p.csv: line 3: z is not a finite number: \"three\""},
      {"x,y,z,u,v\n1,2,3,nan,5\n", "p.csv: line 2: u is not a finite number"},
      {"x,y,z,u,v\n1,2,3,4,1e999\n", "p.csv: line 2: v is not a finite number"},
      {"x,y,z,u,v\n1,2,3,4,\n", "p.csv: line 2: v is not a finite number: \"\""},
      {"x,y,z,u,v\n1,2,3 4,4,5\n", "p.csv: line 2: z is not a finite number"},
  };
  for (const auto& c : cases) {
    try {
      parse_thermal_points_csv(c.text, "p.csv");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Io) << c.text;
      EXPECT_NE(std::string(e.what()).find(c.part), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

TEST(ThermalPointsCsv, MissingFileIsNamed) {
  const auto dir = test::temp_dir("thermal_points_csv");
  const auto path = dir / "absent.csv";
  test::expect_file_error([&] { read_thermal_points_csv(path.string()); }, path, "no such file");
  write_thermal_points_csv((dir / "p.csv").string(), board_points(robot_thermal_rig(), 0, 0));
  EXPECT_GE(read_thermal_points_csv((dir / "p.csv").string()).size(), 150u);
}

}  // namespace
}  // namespace vkp
