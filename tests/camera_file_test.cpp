// Camera files: the plain fx/fy/cx/cy/width/height form and OpenCV's camera_matrix form, in
// YAML and JSON, and the broken files that must be refused with the file and key named.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "engine/core/error.h"
#include <vkpeople/io.hpp>
#include "tests/synthetic_cloud.h"
#include "tests/test_support.h"

namespace vkp {
namespace {

namespace fs = std::filesystem;
using test::write_bytes;

void expect_camera(const Intrinsics& k, double fx, double fy, double cx, double cy, int w, int h) {
  EXPECT_DOUBLE_EQ(k.fx, fx);
  EXPECT_DOUBLE_EQ(k.fy, fy);
  EXPECT_DOUBLE_EQ(k.cx, cx);
  EXPECT_DOUBLE_EQ(k.cy, cy);
  EXPECT_EQ(k.width, w);
  EXPECT_EQ(k.height, h);
}

void expect_camera_error(const fs::path& path, const std::string& part) {
  test::expect_file_error([&] { read_camera_file(path.string()); }, path, part);
}

TEST(CameraFile, ReadsPlainKeysYaml) {
  const auto path = test::temp_dir("camera_yaml") / "cam.yml";
  write_bytes(path, "%YAML:1.0\n---\nfx: 525.0\nfy: 526.5\ncx: 319.5\ncy: 239.5\nwidth: 640\nheight: 480\n");
  expect_camera(read_camera_file(path.string()), 525, 526.5, 319.5, 239.5, 640, 480);
}

TEST(CameraFile, ReadsPlainKeysJson) {
  const auto path = test::temp_dir("camera_json") / "cam.json";
  write_bytes(path, R"({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})");
  expect_camera(read_camera_file(path.string()), 525, 525, 319.5, 239.5, 640, 480);
}

// The form OpenCV's calibration sample writes, produced here by OpenCV itself.
void write_opencv_calibration(const fs::path& path, bool opencv_size_keys) {
  cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
  fs << (opencv_size_keys ? "image_width" : "width") << 640;
  fs << (opencv_size_keys ? "image_height" : "height") << 480;
  fs << "camera_matrix" << (cv::Mat_<double>(3, 3) << 525, 0, 319.5, 0, 524, 239.5, 0, 0, 1);
  fs << "distortion_coefficients" << cv::Mat::zeros(1, 5, CV_64F);
  fs << "avg_reprojection_error" << 0.2;
}

TEST(CameraFile, ReadsCameraMatrixYamlAndJson) {
  const auto dir = test::temp_dir("camera_matrix");
  for (const char* name : {"calib.yml", "calib.yaml", "calib.json"}) {
    for (bool opencv_keys : {true, false}) {
      SCOPED_TRACE(std::string(name) + (opencv_keys ? " image_width" : " width"));
      write_opencv_calibration(dir / name, opencv_keys);
      expect_camera(read_camera_file((dir / name).string()), 525, 524, 319.5, 239.5, 640, 480);
    }
  }
}

TEST(CameraFile, ReadsFloatCameraMatrix) {
  const auto path = test::temp_dir("camera_matrix_f") / "calib.yml";
  write_bytes(path,
              "%YAML:1.0\n---\nimage_width: 320\nimage_height: 240\ncamera_matrix: !!opencv-matrix\n"
              "   rows: 3\n   cols: 3\n   dt: f\n   data: [ 262.5, 0., 159.5, 0., 262.5, 119.5, 0., 0., 1. ]\n");
  expect_camera(read_camera_file(path.string()), 262.5, 262.5, 159.5, 119.5, 320, 240);
}

TEST(CameraFile, WriteThenReadYamlAndJson) {
  const auto dir = test::temp_dir("camera_write");
  const Intrinsics k{525.123456789012, 524.5, 319.25, 239.75, 640, 480};
  for (const char* name : {"out.yml", "out.yaml", "out.json", "OUT.JSON"}) {
    SCOPED_TRACE(name);
    const fs::path path = dir / name;
    write_camera_file(path.string(), k);
    expect_camera(read_camera_file(path.string()), k.fx, k.fy, k.cx, k.cy, k.width, k.height);
  }
  // Only the outputs remain: no temp files.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 4);
  EXPECT_NE(test::read_bytes(dir / "out.json").find('{'), std::string::npos);
}

TEST(CameraFile, WriteRefusesBadExtensionAndBadIntrinsics) {
  const auto dir = test::temp_dir("camera_write_bad");
  EXPECT_THROW(write_camera_file((dir / "cam.txt").string(), Intrinsics{525, 525, 319.5, 239.5, 640, 480}), Error);
  EXPECT_THROW(write_camera_file((dir / "cam.yml").string(), Intrinsics{0, 525, 319.5, 239.5, 640, 480}), Error);
  EXPECT_THROW(write_camera_file((dir / "missing" / "cam.yml").string(), Intrinsics{525, 525, 319.5, 239.5, 640, 480}),
               Error);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(CameraFile, RefusesBadFiles) {
  const auto dir = test::temp_dir("camera_bad");
  const std::string rest = "cx: 319.5\ncy: 239.5\nwidth: 640\nheight: 480\n";
  struct Case {
    const char* name;
    std::string text;
    const char* part;
  };
  const std::vector<Case> cases = {
      {"missing_fx.yml", "%YAML:1.0\n---\nfy: 525\n" + rest, "missing key fx"},
      {"missing_height.json", R"({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640})", "missing key height"},
      {"negative_fx.yml", "%YAML:1.0\n---\nfx: -525\nfy: 525\n" + rest, "fx must be positive"},
      {"zero_fy.json", R"({"fx": 525, "fy": 0, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})", "fy must be positive"},
      {"tiny_fx.json", R"({"fx": 1e-6, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})",
       "not a focal length for a 640x480 image"},
      {"huge_fy.json", R"({"fx": 525, "fy": 1e9, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})",
       "fy = 1e+09 is not a focal length"},
      {"text_fx.json", R"({"fx": "525", "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})",
       "key fx is not a number"},
      {"zero_width.yml", "%YAML:1.0\n---\nfx: 525\nfy: 525\ncx: 319.5\ncy: 239.5\nwidth: 0\nheight: 480\n", "key width"},
      {"half_width.yml", "%YAML:1.0\n---\nfx: 525\nfy: 525\ncx: 319.5\ncy: 239.5\nwidth: 640.5\nheight: 480\n",
       "key width"},
      {"nan_cx.yml", "%YAML:1.0\n---\nfx: 525\nfy: 525\ncx: .nan\ncy: 239.5\nwidth: 640\nheight: 480\n", "finite"},
      {"malformed.yml", "%YAML:1.0\n---\nfx: [525, 1\nfy: {\n", "malformed camera file: line 4"},
      {"nested.json", "{\"fx\": " + std::string(200000, '[') + std::string(200000, ']') + "}", "more than 1024 brackets"},
      {"malformed.json", "{\"fx\": 525, \"fy\": ", "malformed camera file"},
      {"list.json", "[1, 2, 3]", "camera file"},
      {"empty.yml", "", "empty camera file"},
      {"matrix_2x2.yml",
       "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n   rows: 2\n   cols: 2\n"
       "   dt: d\n   data: [ 525., 0., 0., 525. ]\n",
       "camera_matrix must be a 3x3"},
      {"matrix_no_size.yml",
       "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
       "   data: [ 525., 0., 319.5, 0., 525., 239.5, 0., 0., 1. ]\n",
       "missing key image_width (or width)"},
      {"matrix_scalar.yml", "%YAML:1.0\n---\ncamera_matrix: 5\nimage_width: 640\nimage_height: 480\n", "camera_matrix is not an OpenCV matrix"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    write_bytes(dir / c.name, c.text);
    expect_camera_error(dir / c.name, c.part);
  }
  expect_camera_error(dir / "absent.yml", "no such file");
}

// Shapes on which OpenCV's own parser overflows the stack, loops forever, reads past its buffer
// or throws a standard exception: each is refused first, in one line naming the file.
TEST(CameraFile, RefusesWhatOpenCVsParserCannotSurvive) {
  const auto dir = test::temp_dir("camera_hostile");
  struct Case {
    const char* name;
    std::string text;
    const char* part;
  };
  const std::vector<Case> cases = {
      // An apostrophe in a comment once hid every bracket after it from the nesting count.
      {"apostrophe.yml", "%YAML:1.0\n# it's a camera\nfx: " + std::string(200000, '['), "more than 1024"},
      {"dashes.yml", "%YAML:1.0\nfx:\n  " + test::repeated("- ", 100000) + "1\n", "more than 1024"},
      {"tags.yml", "<?xml version=\"1.0\"?>\n<opencv_storage>" + test::repeated("<a>", 100000), "more than 1024"},
      {"after_end.yml", "%YAML:1.0\nfx: 1\n...\n-\n", "line 4: text after the end of the YAML document"},
      {"two_documents.yml", "%YAML:1.0\n---\nfx: 1\n---\n- 2\n-\n", "line 4: a second YAML document"},
      {"indented.yml", "%YAML:1.0\n  fx: 1\n-\n", "line 2: the top level must be a map of keys starting in column 0"},
      {"huge_matrix.yml",
       "%YAML:1.0\n---\nimage_width: 4\nimage_height: 3\ncamera_matrix: !!opencv-matrix\n   rows: 20000\n"
       "   cols: 20000\n   dt: d\n   data: [ 3.5, 0., 1.5, 0., 3.5, 1., 0., 0., 1. ]\n",
       "camera_matrix must be an OpenCV matrix (rows, cols, dt, data) of at most 9 values"},
      // OpenCV would keep the low 32 bits: 4294967360 read as 64, a 64x48 camera.
      {"wrapping_width.yml", "%YAML:1.0\nfx: 52.5\nfy: 52.5\ncx: 31.5\ncy: 23.5\nwidth: 4294967360\nheight: 48\n",
       "line 6: the whole number 4294967360 does not fit in 32 bits"},
      {"wrapping_rows.json", "{\"camera_matrix\": {\"rows\": 4294967299, \"cols\": 3}}",
       "the whole number 4294967299 does not fit"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    write_bytes(dir / c.name, c.text);
    expect_camera_error(dir / c.name, c.part);
  }
  // Long numbers that are not whole ones, or in comments and quotes, are read as before.
  write_bytes(dir / "long_reals.yml", "%YAML:1.0\n# serial 123456789012\nfx: 5250000000000e-11\nfy: 52.50000000000\n"
                                      "cx: 31.5\ncy: 23.5\nwidth: 64\nheight: 48\nname: \"12345678901\"\n");
  EXPECT_DOUBLE_EQ(read_camera_file((dir / "long_reals.yml").string()).fx, 52.5);
  // Found by the fuzz target: a NUL byte made OpenCV throw std::length_error, and "----x" then
  // "-" made it loop forever.
  for (const auto& [name, part] : {std::pair{"regression-nul-in-tag.yml", "a NUL byte at offset 64"},
                                   std::pair{"regression-yaml-second-document-hangs.yml", "\"---\" must be alone"}}) {
    SCOPED_TRACE(name);
    expect_camera_error(test::fuzz_regression("camera_file_fuzz", name), part);
  }
}

CameraSetup full_setup() {
  CameraSetup s;
  s.depth = PinholeCamera(Intrinsics{500, 501, 320.5, 240.5, 640, 480}, Distortion{0.1, -0.02, 0.001, -0.002, 0.003});
  s.stereo = StereoRig{s.depth, 0.12};
  Pose to_thermal;
  to_thermal.rotation = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()).toRotationMatrix();
  to_thermal.translation = {0.05, -0.02, 0.0};
  s.thermal = ThermalCamera{PinholeCamera(Intrinsics{300, 300, 159.5, 119.5, 320, 240}), to_thermal};
  Pose world;
  world.rotation = Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  world.translation = {0, 0, 1.2};
  s.camera_to_world = world;
  return s;
}

TEST(CameraFile, SetupWithEverySectionRoundTrips) {
  const auto dir = test::temp_dir("camera_setup");
  for (const char* name : {"rig.yml", "rig.json"}) {
    SCOPED_TRACE(name);
    const CameraSetup want = full_setup();
    write_camera_setup((dir / name).string(), want);
    const CameraSetup got = read_camera_setup((dir / name).string());
    ASSERT_TRUE(got.depth.distortion() && got.stereo && got.thermal && got.camera_to_world);
    EXPECT_DOUBLE_EQ(got.depth.intrinsics().fy, 501);
    EXPECT_DOUBLE_EQ(got.depth.distortion()->k3, 0.003);
    EXPECT_DOUBLE_EQ(got.stereo->baseline_m, 0.12);
    EXPECT_EQ(got.thermal->camera.width(), 320);
    EXPECT_TRUE(got.thermal->to_thermal.rotation.isApprox(want.thermal->to_thermal.rotation, 1e-12));
    EXPECT_TRUE(got.camera_to_world->translation.isApprox(want.camera_to_world->translation, 1e-12));
    // The plain reader still sees the intrinsics of such a file.
    EXPECT_DOUBLE_EQ(read_camera_file((dir / name).string()).fx, 500);
  }
}

TEST(CameraFile, SetupRefusesBadSections) {
  const auto dir = test::temp_dir("camera_setup_bad");
  const std::string base = "%YAML:1.0\n---\nfx: 525\nfy: 525\ncx: 319.5\ncy: 239.5\nwidth: 640\nheight: 480\n";
  const struct {
    const char *name, *extra, *part;
  } cases[] = {
      {"short_distortion.yml", "distortion: [0.1, 0.2]\n", "distortion must be a list of 5"},
      {"no_baseline.yml", "stereo: { other: 1 }\n", "missing key baseline"},
      {"negative_baseline.yml", "stereo: { baseline: -0.1 }\n", "baseline must be positive"},
      {"thermal_no_pose.yml", "thermal: { fx: 300, fy: 300, cx: 160, cy: 120, width: 320, height: 240 }\n",
       "thermal: rotation must be a list of 9"},
      {"bad_rotation.yml",
       "camera_to_world: { rotation: [1, 0, 0, 0, 2, 0, 0, 0, 1], translation: [0, 0, 1] }\n",
       "camera_to_world: rotation is not a rotation matrix"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    write_bytes(dir / c.name, base + c.extra);
    test::expect_file_error([&] { read_camera_setup((dir / c.name).string()); }, dir / c.name, c.part);
  }
}

}  // namespace
}  // namespace vkp
