// Built into its own binary, linked against the runtime library alone (vkpeople::vkpeople:
// no simulator, trainer or evaluator), through the public headers only: what a robot program
// can do with the library it links.
#include <filesystem>

#include <gtest/gtest.h>

#include <vkpeople/vkpeople.hpp>

namespace {

std::filesystem::path five_people() {
  return std::filesystem::path(VKP_SHARED_DATA_DIR) / "five_people" / "five_people.pcd";
}

TEST(RuntimeOnly, DetectsFivePeopleThroughThePublicApi) {
  if (!std::filesystem::exists(five_people())) GTEST_SKIP() << "shared data absent: " << five_people();
  vkp::DetectorParams params;
  params.backend = vkp::create_backend(vkp::BackendKind::Cpu).backend;
  auto detector = vkp::PeopleDetector::create("rdsf", params);
  const vkp::Detections d =
      detector->detect(vkp::SensorFrame::from_depth(vkp::load_depth_frame(five_people().string(), std::nullopt)));
  EXPECT_EQ(d.people.size(), 5u);
}

TEST(RuntimeOnly, MissingSensorIsNamed) {
  auto detector = vkp::PeopleDetector::create("rdsf", {.backend = vkp::create_backend(vkp::BackendKind::Cpu).backend});
  vkp::SensorFrame frame;
  frame.source = "frame 7";
  try {
    detector->detect(frame);
    FAIL() << "a frame without depth was accepted";
  } catch (const vkp::Error& e) {
    EXPECT_EQ(e.code(), vkp::ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("needs depth"), std::string::npos) << e.what();
  }
}

}  // namespace
