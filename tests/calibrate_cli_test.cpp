// `vkpeople calibrate stereo-thermal` on what `vkpeople simulate --scenario thermal-calibration`
// writes: the JSON against the camera file's true thermal section, --out, and the errors.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vkpeople/io.hpp>
#include "tests/test_support.h"

namespace vkp {
namespace {

namespace fs = std::filesystem;

// One simulated calibration session per test process (seed 3).
const fs::path& calibration_dataset() {
  static const fs::path dir = [] {
    const fs::path d = test::temp_dir("calibrate_cli") / "session";
    const test::CliRun r =
        test::run_vkpeople("simulate --scenario thermal-calibration --frames 1 --seed 3 --out " + d.string());
    EXPECT_EQ(r.status, 0) << r.out;
    return d;
  }();
  return dir;
}

Eigen::Matrix3d rotation_of(const nlohmann::json& j) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r(i, k) = j.at("rotation").at(i).at(k).get<double>();
  return r;
}

Eigen::Vector3d translation_of(const nlohmann::json& j) {
  const auto t = j.at("translation").get<std::vector<double>>();
  return {t.at(0), t.at(1), t.at(2)};
}

double angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle() * 180 / M_PI;
}

TEST(CalibrateCli, SimulatedSessionGivesTheTrueThermalRegistration) {
  const fs::path& dir = calibration_dataset();
  ASSERT_TRUE(fs::exists(dir / "thermal_points.csv"));
  const CameraSetup truth = read_camera_setup((dir / "camera.yml").string());
  ASSERT_TRUE(truth.thermal.has_value());
  const test::CliRun r =
      test::run_vkpeople("calibrate stereo-thermal --points " + (dir / "thermal_points.csv").string() + " --json",
                         "2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const Intrinsics& k = truth.thermal->camera.intrinsics();
  for (const auto* part : {&j, &j.at("linear")}) {
    const bool refined = part == &j;
    const double rotation_tol = refined ? 0.5 : 1.0, translation_tol = refined ? 0.01 : 0.03;
    EXPECT_LT(angle_deg(rotation_of(*part), truth.thermal->to_thermal.rotation), rotation_tol) << r.out;
    EXPECT_LT((translation_of(*part) - truth.thermal->to_thermal.translation).norm(), translation_tol) << r.out;
    EXPECT_NEAR(part->at("focal").get<double>(), k.fx, (refined ? 0.01 : 0.03) * k.fx) << r.out;
    EXPECT_NEAR(part->at("principal_point").at(0).get<double>(), k.cx, 8) << r.out;
    EXPECT_NEAR(part->at("principal_point").at(1).get<double>(), k.cy, 8) << r.out;
    EXPECT_LT(part->at("rms_px").get<double>(), 1.0) << r.out;
  }
  EXPECT_FALSE(j.at("principal_point_given").get<bool>());
}

TEST(CalibrateCli, OutWritesTheCameraFileWithTheCalibratedThermalSection) {
  const fs::path& dir = calibration_dataset();
  const fs::path out = test::temp_dir("calibrate_cli_out") / "calibrated.yml";
  const test::CliRun r = test::run_vkpeople("calibrate stereo-thermal --points " +
                                            (dir / "thermal_points.csv").string() + " --camera " +
                                            (dir / "camera.yml").string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2) << r.out;  // refined, then linear
  const CameraSetup truth = read_camera_setup((dir / "camera.yml").string());
  const CameraSetup got = read_camera_setup(out.string());
  ASSERT_TRUE(got.thermal.has_value() && got.stereo.has_value());
  EXPECT_EQ(got.stereo->baseline_m, truth.stereo->baseline_m);
  EXPECT_EQ(got.depth.intrinsics().fx, truth.depth.intrinsics().fx);
  const Intrinsics& k = got.thermal->camera.intrinsics();
  EXPECT_EQ(k.width, 320);
  EXPECT_EQ(k.height, 240);
  EXPECT_EQ(k.cx, truth.thermal->camera.intrinsics().cx);  // given by --camera, so kept
  EXPECT_NEAR(k.fx, truth.thermal->camera.intrinsics().fx, 0.01 * k.fx);
  EXPECT_LT(angle_deg(got.thermal->to_thermal.rotation, truth.thermal->to_thermal.rotation), 0.5);
  EXPECT_LT((got.thermal->to_thermal.translation - truth.thermal->to_thermal.translation).norm(), 0.01);
}

TEST(CalibrateCli, BadInputGivesOneLineNamingIt) {
  const fs::path& dir = calibration_dataset();
  const fs::path tmp = test::temp_dir("calibrate_cli_bad");
  const std::string points = (dir / "thermal_points.csv").string();
  const auto write = [&](const char* name, const std::string& text) {
    std::ofstream(tmp / name) << text;
    return (tmp / name).string();
  };
  const std::string header = write("header.csv", "x,y,z,u\n1,2,3,4\n");
  const std::string line3 = write("line3.csv", "x,y,z,u,v\n0.1,0.2,2,100,100\n0.1,oops,2,100,100\n");
  const std::string few = write("few.csv", "x,y,z,u,v\n0.1,0.2,2,100,100\n0.3,0.2,2,120,100\n");
  const std::string no_thermal =
      write("depth_only.yml", "%YAML:1.0\nfx: 531.4\nfy: 531.4\ncx: 319.5\ncy: 239.5\nwidth: 640\nheight: 480\n");
  const fs::path never = tmp / "never.yml";
  const std::string calibrate = "calibrate stereo-thermal --points ";
  test::expect_one_line_error(calibrate + (tmp / "absent.csv").string(), "absent.csv: no such file");
  test::expect_one_line_error(calibrate + header, "header.csv: line 1: the header must be x,y,z,u,v");
  test::expect_one_line_error(calibrate + line3 + " --json", "line3.csv: line 3: y is not a finite number");
  test::expect_one_line_error(calibrate + few, "few.csv: stereo-thermal calibration: 2 correspondences");
  test::expect_one_line_error(calibrate + points + " --out /nonexistent/dir/cam.yml", "--out");
  test::expect_one_line_error(calibrate + points + " --out " + never.string(), "--out: needs --camera", never);
  test::expect_one_line_error(calibrate + points + " --camera " + no_thermal + " --out " + never.string(),
                              "--thermal-size", never);
  test::expect_one_line_error(
      calibrate + points + " --camera " + no_thermal + " --thermal-size 320by240 --out " + never.string(),
      "--thermal-size: expected WxH", never);
  test::expect_one_line_error(calibrate + header + " --camera " + no_thermal + " --thermal-size 320x240 --out " +
                                  never.string(),
                              "header.csv", never);
  test::expect_one_line_error("calibrate stereo-thermal", "--points");
  test::expect_one_line_error("calibrate", "stereo-thermal");
}

TEST(CalibrateCli, ThermalSizeFillsInWhatTheCameraFileLacks) {
  const fs::path& dir = calibration_dataset();
  const fs::path tmp = test::temp_dir("calibrate_cli_size");
  std::ofstream(tmp / "depth_only.yml") << "%YAML:1.0\nfx: 531.4\nfy: 531.4\ncx: 319.5\ncy: 239.5\nwidth: 640\nheight: 480\n"
                                           "stereo:\n  baseline: 0.12\n";
  const fs::path out = tmp / "with_thermal.json";
  const test::CliRun r = test::run_vkpeople("calibrate stereo-thermal --linear --points " +
                                            (dir / "thermal_points.csv").string() + " --camera " +
                                            (tmp / "depth_only.yml").string() + " --thermal-size 320x240 --out " +
                                            out.string() + " --json", "2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("rms_px"), j.at("linear").at("rms_px"));  // --linear reports the seed's solution
  const CameraSetup got = read_camera_setup(out.string());
  ASSERT_TRUE(got.thermal.has_value());
  EXPECT_EQ(got.thermal->camera.width(), 320);
  EXPECT_EQ(got.thermal->camera.intrinsics().fx, j.at("focal").get<double>());
}

}  // namespace
}  // namespace vkp
