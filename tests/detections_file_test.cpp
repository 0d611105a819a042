// Detections files as `vkpeople eval`, `track --detections` and datasets read them: a round trip,
// and the hostile files refused with one line naming the file and the key.
#include <gtest/gtest.h>

#include <climits>

#include "engine/core/error.h"
#include <vkpeople/io.hpp>
#include "tests/test_support.h"

namespace vkp {
namespace {

void expect_parse_error(const std::string& text, const std::string& part) {
  try {
    parse_detections(text, "P.json");
    ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("P.json: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(part), std::string::npos) << "expected '" << part << "' in: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(DetectionsFile, WholeNumbersWrittenAsFloatsAreRead) {
  const DetectionsFile f = parse_detections(
      R"({"camera": {"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640.0, "height": 480},
          "timing_ms": {"median": 1, "p90": 2, "runs": 3.0},
          "frames": [{"frame": 7.0, "detections": [{"center": [0, 0, 2], "track_id": 4}]}]})",
      "P.json");
  EXPECT_EQ(f.camera->width, 640);
  EXPECT_EQ(f.timing_ms->runs, 3);
  ASSERT_EQ(f.frames.size(), 1u);
  EXPECT_EQ(f.frames[0].frame, 7);
  EXPECT_EQ(f.frames[0].detections[0].track_id, 4);
}

// Numbers that a cast would have wrapped or made undefined (1e300 as an int) are refused as read.
TEST(DetectionsFile, RefusesNumbersOutOfRange) {
  expect_parse_error(R"({"frames": [{"frame": 1e300, "detections": []}]})",
                     "frames[0]: \"frame\" must be a whole number in 0..2147483647");
  expect_parse_error(R"({"frames": [{"frame": 2.5, "detections": []}]})", "\"frame\" must be a whole number");
  expect_parse_error(R"({"frames": [{"frame": -1, "detections": []}]})", "\"frame\" must be a whole number");
  expect_parse_error(R"({"camera": {"fx": 1, "fy": 1, "cx": 0, "cy": 0, "width": 1e10, "height": 3}, "frames": []})",
                     "camera: \"width\" must be a whole number in 1..100000");
  expect_parse_error(R"({"timing_ms": {"median": 1, "p90": 2, "runs": -1}, "frames": []})",
                     "timing_ms: \"runs\" must be a whole number");
  expect_parse_error(R"({"frames": [{"detections": [{"center": [0, 0, 1], "track_id": 4294967297}]}]})",
                     "detections[0]: \"track_id\" must be an integer in -2147483648..2147483647");
  expect_parse_error(R"({"frames": [{"detections": [{"center": [0, 0, 1], "track_id": 1.5}]}]})",
                     "\"track_id\" must be an integer or null");
}

// A zero or scaled normal would put every person at a wrong or NaN height above the floor.
TEST(DetectionsFile, RefusesAGroundPlaneWithoutAUnitNormal) {
  expect_parse_error(R"({"ground_plane": [0, 0, 0, 1.2], "frames": []})",
                     "\"ground_plane\": the normal (a, b, c) must have unit length, has 0");
  expect_parse_error(R"({"ground_plane": [0, -2, 0, 1.2], "frames": []})", "must have unit length, has 2");
  EXPECT_TRUE(parse_detections(R"({"ground_plane": [0, -0.96, -0.28, 2.2], "frames": []})", "P.json").ground_plane);
}

TEST(DetectionsFile, RefusesJsonNestedDeeperThanAnyDetectionsFile) {
  expect_parse_error("{\"frames\": " + std::string(100000, '[') + std::string(100000, ']') + "}",
                     "JSON nested deeper than 64 levels");
}

TEST(DetectionsFile, FuzzRegressionIsRefusedNamingTheFile) {
  const auto path = test::fuzz_regression("detections_fuzz", "regression-frame-1e300.json");
  test::expect_file_error([&] { read_detections(path.string()); }, path, "\"frame\" must be a whole number");
}

}  // namespace
}  // namespace vkp
