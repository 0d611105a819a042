// 16-bit depth PNGs in millimetres: round trip, what becomes "no reading", and the images
// that are not depth PNGs at all.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include <vkpeople/io.hpp>
#include "tests/synthetic_cloud.h"
#include "tests/test_support.h"

namespace vkp {
namespace {

namespace fs = std::filesystem;

const Intrinsics kCamera{52.5, 52.5, 3.5, 1.5, 8, 4};

void expect_png_error(const fs::path& path, const Intrinsics& k, const std::string& part) {
  test::expect_file_error([&] { read_depth_png(path.string(), k); }, path, part);
}

DepthFrame frame_of(std::vector<float> depth) {
  DepthFrame f;
  f.width = kCamera.width;
  f.height = kCamera.height;
  f.depth_m = std::move(depth);
  return f;
}

TEST(DepthPng, RoundTripInMillimetres) {
  const auto dir = test::temp_dir("depth_png_round_trip");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> depth(32);
  for (int i = 0; i < 32; ++i) depth[i] = 0.5f + 0.123f * i;
  // no reading: NaN, zero, negative, infinite, beyond 65.535 m, below half a millimetre
  depth[1] = nan;
  depth[2] = 0;
  depth[3] = -1;
  depth[4] = std::numeric_limits<float>::infinity();
  depth[5] = 65.6f;
  depth[6] = 0.0004f;
  depth[7] = 65.535f;  // the largest depth a 16-bit PNG holds
  const fs::path path = dir / "depth.png";
  write_depth_png(path.string(), frame_of(depth));
  EXPECT_FALSE(fs::exists(dir / "depth.tmp.png"));

  const cv::Mat raw = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(raw.type(), CV_16UC1);
  EXPECT_EQ(raw.at<std::uint16_t>(0, 0), 500);
  EXPECT_EQ(raw.at<std::uint16_t>(0, 7), 65535);
  EXPECT_EQ(raw.at<std::uint16_t>(1, 0), static_cast<std::uint16_t>(std::lround((0.5f + 0.123f * 8) * 1000.0)));

  const DepthFrame back = read_depth_png(path.string(), kCamera);
  EXPECT_EQ(back.width, 8);
  EXPECT_EQ(back.height, 4);
  ASSERT_TRUE(back.camera.has_value());
  EXPECT_EQ(back.camera->fx, kCamera.fx);
  EXPECT_EQ(back.source, path.string());
  for (int i = 0; i < 32; ++i) {
    SCOPED_TRACE(i);
    if (i >= 1 && i <= 6) {
      EXPECT_TRUE(std::isnan(back.depth_m[i]));
    } else {
      EXPECT_NEAR(back.depth_m[i], depth[i], 0.0005f);
      EXPECT_EQ(back.depth_m[i], static_cast<float>(std::lround(depth[i] * 1000.0)) / 1000.0f);
    }
  }
}

TEST(DepthPng, RefusesWrongSizeNamingBoth) {
  const auto path = test::temp_dir("depth_png_size") / "small.png";
  write_depth_png(path.string(), frame_of(std::vector<float>(32, 1.0f)));
  Intrinsics other = kCamera;
  other.width = 640;
  other.height = 480;
  expect_png_error(path, other, "is 8x4 but the camera is 640x480");
}

TEST(DepthPng, RefusesImagesThatAreNotDepth) {
  const auto dir = test::temp_dir("depth_png_bad");
  cv::imwrite((dir / "eight_bit.png").string(), cv::Mat(4, 8, CV_8UC1, cv::Scalar(7)));
  expect_png_error(dir / "eight_bit.png", kCamera, "16-bit single-channel");
  cv::imwrite((dir / "colour16.png").string(), cv::Mat(4, 8, CV_16UC3, cv::Scalar(7, 8, 9)));
  expect_png_error(dir / "colour16.png", kCamera, "16-bit single-channel");
  test::write_bytes(dir / "empty.png", "");
  expect_png_error(dir / "empty.png", kCamera, "cannot read as an image");
  test::write_bytes(dir / "text.png", "not a png at all");
  expect_png_error(dir / "text.png", kCamera, "cannot read as an image");
  expect_png_error(dir / "absent.png", kCamera, "no such file");
}

TEST(DepthPng, RefusesTruncatedPng) {
  const auto dir = test::temp_dir("depth_png_cut");
  write_depth_png((dir / "full.png").string(), frame_of(std::vector<float>(32, 1.25f)));
  const std::string bytes = test::read_bytes(dir / "full.png");
  for (std::size_t n : {std::size_t{8}, std::size_t{20}, bytes.size() / 2}) {
    SCOPED_TRACE(n);
    test::write_bytes(dir / "cut.png", bytes.substr(0, n));
    expect_png_error(dir / "cut.png", kCamera, "cut.png");
  }
  // Cut before its end, a PNG is refused by its own structure, so libpng never gets to print
  // its own line: the command says one line, ours.
  test::write_bytes(dir / "half.png", bytes.substr(0, bytes.size() / 2));
  expect_png_error(dir / "half.png", kCamera, "not a whole PNG");
  write_camera_file((dir / "camera.yml").string(), kCamera);
  test::expect_one_line_error("detect --input " + (dir / "half.png").string() + " --camera " +
                                  (dir / "camera.yml").string(),
                              "half.png");
}

TEST(DepthPng, WriteRefusesBadFrameOrExtension) {
  const auto dir = test::temp_dir("depth_png_write_bad");
  EXPECT_THROW(write_depth_png((dir / "a.png").string(), frame_of(std::vector<float>(31, 1.0f))), Error);
  EXPECT_THROW(write_depth_png((dir / "a.jpg").string(), frame_of(std::vector<float>(32, 1.0f))), Error);
  EXPECT_THROW(write_depth_png((dir / "missing" / "a.png").string(), frame_of(std::vector<float>(32, 1.0f))), Error);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace vkp
