// vkpeople disparity as scripts call it: a 16-bit disparity PNG and a JSON summary on a
// Middlebury pair (both backends, the same map), foreground-only, and one-line errors for bad
// input without an output file left behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "eval/disparity_metric.h"
#include "engine/stereo/stereo_image.h"
#include "test_support.h"

namespace vkp {
namespace {


std::string tsukuba(const char* file) {
  return (test::shared_data_dir() / "middlebury" / "tsukuba" / file).string();
}

TEST(DisparityCli, TsukubaGivesTheSameMapOnBothBackends) {
  VKP_REQUIRE_DATA(left, "middlebury/tsukuba/scene1.row3.col3.ppm");
  const auto dir = test::temp_dir("disparity_cli");
  std::vector<uint16_t> maps[2];
  int i = 0;
  for (const char* backend : {"cpu", "vulkan"}) {
    const auto out = dir / (std::string(backend) + ".png");
    const auto r = test::run_vkpeople("disparity --left " + left.string() + " --right " +
                                          tsukuba("scene1.row3.col4.ppm") + " --max-disparity 16 --backend " + backend +
                                          " --out " + out.string() + " --repeat 2 --json",
                                      "2>/dev/null");
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["width"], 384);
    EXPECT_EQ(j["height"], 288);
    EXPECT_EQ(j["method"], "bm");
    EXPECT_EQ(j["timing_ms"]["runs"], 2);
    EXPECT_GT(j["valid_fraction"].get<double>(), 0.8);
    EXPECT_NE(j["backend"].get<std::string>().find(backend), std::string::npos) << j["backend"];
    const DisparityMap d = read_disparity_png(out.string());
    const MiddleburyPair p = load_middlebury_pair(test::shared_data_dir().string(), "tsukuba");
    EXPECT_LT(score_disparity(d, p.truth).bad_fraction(), 0.141) << "no worse than OpenCV's StereoBM (README)";
    maps[i++] = d.values;
  }
  EXPECT_EQ(maps[0], maps[1]);
}

TEST(DisparityCli, ForegroundMaskLeavesTheBackgroundEmpty) {
  VKP_REQUIRE_DATA(left, "middlebury/tsukuba/scene1.row3.col3.ppm");
  const auto dir = test::temp_dir("disparity_cli_fg");
  cv::Mat mask(288, 384, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(100, 50, 120, 150)).setTo(255);
  ASSERT_TRUE(cv::imwrite((dir / "mask.png").string(), mask));
  const auto out = dir / "d.png";
  const auto r = test::run_vkpeople("disparity --backend cpu --left " + left.string() + " --right " +
                                    tsukuba("scene1.row3.col4.ppm") + " --max-disparity 16 --cost census --foreground " +
                                    (dir / "mask.png").string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const DisparityMap d = read_disparity_png(out.string());
  size_t inside = 0, outside = 0;
  for (int y = 0; y < 288; ++y)
    for (int x = 0; x < 384; ++x) (mask.at<uint8_t>(y, x) ? inside : outside) += d.at(x, y) != 0;
  EXPECT_EQ(outside, 0u);
  EXPECT_GT(inside, 120u * 150u * 8 / 10);
}

TEST(DisparityCli, BadInputGivesOneLineNamingIt) {
  VKP_REQUIRE_DATA(left, "middlebury/tsukuba/scene1.row3.col3.ppm");
  const auto dir = test::temp_dir("disparity_cli_bad");
  std::ofstream(dir / "empty.png").close();
  ASSERT_TRUE(cv::imwrite((dir / "small.png").string(), cv::Mat(100, 80, CV_8UC1, cv::Scalar(3))));
  const std::string right = tsukuba("scene1.row3.col4.ppm");
  const std::string pair = "--left " + left.string() + " --right " + right;
  const struct {
    std::string args, names;
  } cases[] = {
      {"--left /nonexistent/l.png --right " + right + " --max-disparity 16", "l.png"},
      {"--left " + left.string() + " --right " + (dir / "small.png").string() + " --max-disparity 16", "small.png"},
      {"--left " + (dir / "empty.png").string() + " --right " + right + " --max-disparity 16", "empty.png"},
      {pair + " --max-disparity 0", "--max-disparity"},
      {pair + " --max-disparity 1000", "--max-disparity"},
      {pair + " --max-disparity x", "--max-disparity"},
      {pair + " --max-disparity 16 --block 4", "--block"},
      {pair + " --max-disparity 16 --cost ncc", "--cost"},
      {pair + " --max-disparity 16 --method hog", "--method"},
      {pair + " --max-disparity 16 --method sgm --cost census", "--cost"},
      {pair + " --max-disparity 18 --method sgm", "--max-disparity"},
      {pair + " --max-disparity 16 --background bg.yml", "--background"},
      {pair + " --max-disparity 16 --foreground " + (dir / "small.png").string(), "small.png"},
      {pair + " --max-disparity 16 --repeat 0", "--repeat"},
  };
  const auto out = dir / "never.png";
  for (const auto& c : cases)
    test::expect_one_line_error("disparity --backend cpu " + c.args + " --out " + out.string(), c.names, out);
  const auto r = test::run_vkpeople("disparity --backend cpu " + pair + " --max-disparity 16 --out " +
                                    (dir / "d.jpg").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("d.jpg"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "d.jpg"));
}

}  // namespace
}  // namespace vkp
