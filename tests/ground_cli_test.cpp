// `vkpeople ground` as scripts call it: the JSON on the real frame, the text line, the errors.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vkpeople/frames.hpp>
#include <vkpeople/io.hpp>
#include "tests/test_support.h"

namespace vkp {
namespace {

TEST(GroundCli, JsonOnFivePeopleMatchesPcl) {
  VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
  const test::CliRun r = test::run_vkpeople("ground --input " + path.string() + " --json", "2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const auto p = j.at("ground_plane").get<std::vector<double>>();
  ASSERT_EQ(p.size(), 4u);
  // PCL's plane in our sign (normal up, d = camera height): within 2 deg and 3 cm.
  const double dot = 0.0103586 * p[0] - 0.997011 * p[1] - 0.0765573 * p[2];
  EXPECT_LT(std::acos(std::min(1.0, dot)) * 180 / M_PI, 2.0);
  EXPECT_NEAR(p[3], 1.26614, 0.03);
  EXPECT_DOUBLE_EQ(j.at("camera_height").get<double>(), p[3]);
  EXPECT_NEAR(j.at("tilt_deg").get<double>(), std::asin(-p[2]) * 180 / M_PI, 1e-9);
  EXPECT_GT(j.at("inliers").get<int>(), 100);
  EXPECT_LE(j.at("support").get<int>(), j.at("inliers").get<int>());
  EXPECT_LE(j.at("inliers").get<int>(), j.at("samples").get<int>());
}

TEST(GroundCli, TextIsOneLine) {
  VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
  const test::CliRun r = test::run_vkpeople("ground --input " + path.string(), "2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("m above it"), std::string::npos) << r.out;
}

TEST(GroundCli, BadInputGivesOneLineNamingIt) {
  const auto dir = test::temp_dir("ground_cli");
  const std::string text = (dir / "notes.txt").string();
  FILE* f = std::fopen(text.c_str(), "w");
  std::fputs("not a frame\n", f);
  std::fclose(f);
  const struct {
    std::string args, names;
    int status;
  } cases[] = {
      {"ground --input /nonexistent/missing.pcd", "missing.pcd", 1},
      {"ground --input " + text, "notes.txt", 1},
      {"ground", "--input", 2},
      {"ground --input x.pcd --frobnicate", "--frobnicate", 2},
  };
  for (const auto& c : cases) {
    const test::CliRun r = test::run_vkpeople(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << " printed:\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << c.args << " printed:\n" << r.out;
    EXPECT_NE(r.out.find(c.names), std::string::npos) << c.args << " printed:\n" << r.out;
  }
}

TEST(GroundCli, WallOnlyHasNoFloor) {
  const auto dir = test::temp_dir("ground_cli_wall");
  const std::string png = (dir / "wall.png").string(), cam = (dir / "cam.yml").string();
  DepthFrame wall;
  wall.width = 160;
  wall.height = 120;
  wall.depth_m.assign(160 * 120, 1.5f);  // a wall facing the camera fills the view
  write_depth_png(png, wall);
  write_camera_file(cam, Intrinsics{131.25, 131.25, 79.5, 59.5, 160, 120});
  const test::CliRun r = test::run_vkpeople("ground --input " + png + " --camera " + cam + " --json");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("wall.png: no floor plane found"), std::string::npos) << r.out;
}

TEST(GroundCli, HelpExitsZero) {
  const test::CliRun r = test::run_vkpeople("ground --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--camera"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace vkp
