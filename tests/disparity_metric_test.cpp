// The stereo metric on hand-made maps (README: known truth only, 10-px border left out, missing
// or off by more than 1 px is bad), the Middlebury loader, and the stereo image reader/writer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "eval/disparity_metric.h"
#include "engine/stereo/stereo_image.h"
#include "test_support.h"

namespace vkp {
namespace {

DisparityTruth flat_truth(int w, int h, float d) {
  return {{w, h}, std::vector<float>(static_cast<size_t>(w) * h, d)};
}

DisparityMap flat_map(int w, int h, uint16_t v) { return {{w, h}, std::vector<uint16_t>(static_cast<size_t>(w) * h, v)}; }

TEST(DisparityMetric, CountsMissingAndWrongInsideTheBorderOnly) {
  // 30x24 with a 10-px border leaves a 10x4 interior: 40 scored pixels.
  const DisparityTruth truth = flat_truth(30, 24, 5.0f);
  DisparityMap map = flat_map(30, 24, 5 * 16);
  EXPECT_EQ(score_disparity(map, truth).scored, 40u);
  EXPECT_EQ(score_disparity(map, truth).bad_fraction(), 0.0);

  map.values[0] = 0;                       // in the border: not scored
  map.values[12 * 30 + 12] = 0;            // missing
  map.values[12 * 30 + 13] = 16 * 6 + 1;   // 6.0625 px: off by 1.0625 > 1
  map.values[12 * 30 + 14] = 16 * 6;       // 6.0 px: off by exactly 1, still good
  map.values[12 * 30 + 15] = 16 * 4 - 1;   // 3.9375 px: off by 1.0625
  const DisparityScore s = score_disparity(map, truth);
  EXPECT_EQ(s.scored, 40u);
  EXPECT_EQ(s.missing, 1u);
  EXPECT_EQ(s.wrong, 2u);
  EXPECT_DOUBLE_EQ(s.bad_fraction(), 3.0 / 40.0);
}

TEST(DisparityMetric, UnknownTruthIsNotScoredAndAnEmptyMapIsAllBad) {
  DisparityTruth truth = flat_truth(25, 25, 7.5f);
  truth.disparity[12 * 25 + 12] = 0;  // unknown
  const DisparityScore s = score_disparity(flat_map(25, 25, 0), truth);
  EXPECT_EQ(s.scored, 24u);  // 5x5 interior minus the unknown one
  EXPECT_EQ(s.missing, 24u);
  EXPECT_DOUBLE_EQ(s.bad_fraction(), 1.0);
  EXPECT_DOUBLE_EQ(score_disparity(flat_map(25, 25, 0), truth, 0).bad_fraction(), 1.0);
  EXPECT_EQ(score_disparity(flat_map(25, 25, 0), truth, 0).scored, 624u);
}

TEST(DisparityMetric, SizeMismatchIsAnError) {
  EXPECT_THROW(score_disparity(flat_map(10, 10, 1), flat_truth(10, 11, 1.0f)), Error);
}

TEST(DisparityMetric, LoadsTheMiddleburyPairsWithTheirScales) {
  VKP_REQUIRE_DATA(dir, "middlebury/teddy/im2.png");
  const std::string data = test::shared_data_dir().string();
  const struct {
    const char* name;
    int width, height;
    float max_truth;
  } expected[] = {{"tsukuba", 384, 288, 14.0f}, {"venus", 434, 383, 20.0f}, {"teddy", 450, 375, 64.0f}};
  for (const auto& e : expected) {
    const MiddleburyPair p = load_middlebury_pair(data, e.name);
    EXPECT_EQ(p.views.left.shape, (ImageShape{e.width, e.height})) << e.name;
    EXPECT_EQ(p.views.right.shape, p.views.left.shape) << e.name;
    float hi = 0;
    for (float d : p.truth.disparity) hi = std::max(hi, d);
    EXPECT_LE(hi, e.max_truth) << e.name;
    EXPECT_GT(hi, e.max_truth * 0.6f) << e.name;
  }
  EXPECT_THROW(load_middlebury_pair(data, "cones"), Error);
}

TEST(StereoImage, ReadsColourAsGreyAndChecksSizes) {
  const auto dir = test::temp_dir("stereo_image");
  const cv::Mat colour(6, 9, CV_8UC3, cv::Scalar(10, 200, 30));
  ASSERT_TRUE(cv::imwrite((dir / "c.ppm").string(), colour));
  ASSERT_TRUE(cv::imwrite((dir / "small.png").string(), cv::Mat(5, 9, CV_8UC1, cv::Scalar(1))));
  ASSERT_TRUE(cv::imwrite((dir / "deep.png").string(), cv::Mat(6, 9, CV_16UC1, cv::Scalar(1))));
  std::ofstream(dir / "empty.png").close();

  const GrayImage g = read_gray_image((dir / "c.ppm").string());
  EXPECT_EQ(g.shape, (ImageShape{9, 6}));
  // OpenCV's luminance: 0.299 R + 0.587 G + 0.114 B with B=10, G=200, R=30.
  EXPECT_NEAR(g.at(4, 3), 0.299 * 30 + 0.587 * 200 + 0.114 * 10, 1.0);

  test::expect_file_error([&] { read_gray_image((dir / "none.png").string()); }, dir / "none.png", "no such file");
  test::expect_file_error([&] { read_gray_image((dir / "empty.png").string()); }, dir / "empty.png", "cannot read");
  test::expect_file_error([&] { read_gray_image((dir / "deep.png").string()); }, dir / "deep.png", "8-bit");
  test::expect_file_error([&] { read_stereo_pair((dir / "c.ppm").string(), (dir / "small.png").string()); },
                          dir / "small.png", "9x5");
}

TEST(StereoImage, DisparityPngRoundTripsAndIsWrittenAtomically) {
  const auto dir = test::temp_dir("disparity_png");
  DisparityMap m{{7, 3}, {}};
  for (int i = 0; i < 21; ++i) m.values.push_back(static_cast<uint16_t>(i * 3000));
  write_disparity_png((dir / "d.png").string(), m);
  const DisparityMap back = read_disparity_png((dir / "d.png").string());
  EXPECT_EQ(back.shape, m.shape);
  EXPECT_EQ(back.values, m.values);
  test::expect_file_error([&] { write_disparity_png((dir / "d.jpg").string(), m); }, dir / "d.jpg", ".png");
  EXPECT_THROW(write_disparity_png((dir / "no_dir" / "d.png").string(), m), Error);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "d.png") << "a temporary file was left behind";
}

}  // namespace
}  // namespace vkp
