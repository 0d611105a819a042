// From a command-line path to a depth frame with its camera: PCD with and without a camera
// file, depth PNGs, and the one-line errors for everything else.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include <vkpeople/io.hpp>
#include <vkpeople/log.hpp>
#include "tests/synthetic_cloud.h"
#include "tests/test_support.h"

namespace vkp {
namespace {

namespace fs = std::filesystem;

std::string load_error(const std::string& path, const std::optional<std::string>& camera) {
  try {
    load_depth_frame(path, camera);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(FrameLoader, PcdWithoutCameraRecoversAndSaysSo) {
  const auto dir = test::temp_dir("loader_pcd");
  const std::string path = (dir / "scene.PCD").string();  // extension is case-insensitive
  write_pcd(path, test::synthetic_cloud(test::small_camera(), true), PcdEncoding::BinaryCompressed);
  std::string said;
  set_log_callback([&](LogLevel level, std::string_view m) {
    EXPECT_EQ(level, LogLevel::Info);
    said += std::string(m) + "\n";
  });
  const DepthFrame f = load_depth_frame(path, std::nullopt);
  set_log_callback({});
  ASSERT_TRUE(f.camera.has_value());
  EXPECT_NEAR(f.camera->fx, 52.5, 1e-3);
  EXPECT_NEAR(f.camera->cy, 23.5, 1e-3);
  EXPECT_EQ(f.source, path);
  EXPECT_TRUE(f.has_rgb());
  EXPECT_EQ(said.rfind(path + " has no camera file; recovered fx=52.50 fy=52.50 cx=31.50 cy=23.50 from ", 0),
            0u)
      << said;
  EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
}

TEST(FrameLoader, PcdWithCameraFile) {
  const auto dir = test::temp_dir("loader_pcd_camera");
  const std::string pcd = (dir / "scene.pcd").string(), cam = (dir / "cam.yml").string();
  write_pcd(pcd, test::synthetic_cloud(test::small_camera(), false), PcdEncoding::Binary);
  Intrinsics k = test::small_camera();
  k.fx = 60;  // the file wins over what the points imply
  write_camera_file(cam, k);
  const DepthFrame f = load_depth_frame(pcd, cam);
  ASSERT_TRUE(f.camera.has_value());
  EXPECT_EQ(f.camera->fx, 60);
  k.width = 640;
  k.height = 480;
  const std::string wrong = (dir / "vga.json").string();
  write_camera_file(wrong, k);
  const std::string msg = load_error(pcd, wrong);
  EXPECT_NE(msg.find("scene.pcd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("vga.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("64x48"), std::string::npos) << msg;
  EXPECT_NE(msg.find("640x480"), std::string::npos) << msg;
}

TEST(FrameLoader, DepthPngNeedsCamera) {
  const auto dir = test::temp_dir("loader_png");
  const std::string png = (dir / "x.png").string(), cam = (dir / "cam.json").string();
  DepthFrame d;
  d.width = 64;
  d.height = 48;
  d.depth_m.assign(64 * 48, 2.0f);
  write_depth_png(png, d);
  EXPECT_EQ(load_error(png, std::nullopt), png + ": a depth PNG needs a camera file (camera_path)");
  write_camera_file(cam, test::small_camera());
  const DepthFrame f = load_depth_frame(png, cam);
  ASSERT_TRUE(f.camera.has_value());
  EXPECT_EQ(f.camera->width, 64);
  EXPECT_EQ(f.at(3, 3), 2.0f);
}

TEST(FrameLoader, RefusesMissingAndUnknownFiles) {
  const auto dir = test::temp_dir("loader_bad");
  const std::string missing = (dir / "x.pcd").string();
  EXPECT_EQ(load_error(missing, std::nullopt), missing + ": no such file");
  const std::string txt = (dir / "notes.txt").string();
  test::write_bytes(txt, "hello");
  const std::string msg = load_error(txt, std::nullopt);
  EXPECT_NE(msg.find("notes.txt"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'.txt'"), std::string::npos) << msg;
  const std::string png = (dir / "y.png").string();
  test::write_bytes(png, "x");
  const std::string no_cam = load_error(png, (dir / "cam.yml").string());
  EXPECT_NE(no_cam.find("cam.yml: no such file"), std::string::npos) << no_cam;
}

}  // namespace
}  // namespace vkp
