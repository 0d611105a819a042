// Seed 003's host steps by hand: a histogram whose filled bins, local and second-order maxima and
// slices are known; an RPROP descent over distance maps whose minimum is known; the start
// section; the area rule; the model file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/slices/head_shoulder_template.h"
#include "engine/slices/histogram_slices.h"
#include "engine/slices/slice_regions.h"
#include "engine/slices/slices_model.h"
#include "engine/slices/template_fit.h"
#include "test_support.h"

namespace vkp::slices {
namespace {

// Two mounds, peaks at bin 20 (1000) and 60 (500); a bump at 25 (300) on the first one's right
// side; bin 40 empty between 10 and 30; bin 0 (discarded pixels) huge.
std::vector<uint32_t> two_mounds() {
  std::vector<uint32_t> h(kSliceBins, 0);
  h[0] = 100000;
  const uint32_t left[] = {100, 300, 600, 800, 1000, 800, 600, 400, 250, 300, 250, 150, 50};  // bins 16..28
  for (int i = 0; i < 13; ++i) h[16 + i] = left[i];
  h[39] = 10;
  h[41] = 30;
  const uint32_t right[] = {200, 350, 500, 350, 200};  // bins 58..62
  for (int i = 0; i < 5; ++i) h[58 + i] = right[i];
  return h;
}

TEST(HistogramSlices, EmptyBinsTakeTheirNeighboursMean) {
  const std::vector<double> h = fill_empty_bins(two_mounds());
  EXPECT_EQ(h[0], 0);              // discarded pixels ignored
  EXPECT_DOUBLE_EQ(h[40], 20);     // (10 + 30) / 2
  EXPECT_DOUBLE_EQ(h[15], 50);     // (0 + 100) / 2
  EXPECT_DOUBLE_EQ(h[38], 5);      // (0 + 10) / 2: the mean of the counts as counted, not as filled
  EXPECT_DOUBLE_EQ(h[100], 0);
  EXPECT_DOUBLE_EQ(h[20], 1000);   // a counted bin keeps its count
}

TEST(HistogramSlices, SecondOrderMaximaStandOutAmongTheMaxima) {
  const std::vector<double> h = fill_empty_bins(two_mounds());
  // Bin 41 (30) is a local maximum too: its left neighbour was filled to 20, its right to 15.
  EXPECT_EQ(local_maxima(h), (std::vector<int>{20, 25, 41, 60}));
  // Among the maxima 1000, 300, 30, 500: 1000 and 500 are maxima of the maxima.
  EXPECT_EQ(second_order_maxima(h, local_maxima(h), 100), (std::vector<int>{20, 60}));
  // With omega 600 the second mound (500 - 30 = 470 over its neighbours) no longer stands out.
  EXPECT_EQ(second_order_maxima(h, local_maxima(h), 600), (std::vector<int>{20}));
}

TEST(HistogramSlices, SlicesGrowDownBothSidesUntilTheSlopeTurns) {
  const std::vector<double> h = fill_empty_bins(two_mounds());
  // Left of 20: 800, 600, 300, 100 and the filled 50 down to bin 15, then 0 stops it. Right:
  // 800, 600, 400, 250 and the bump at 25 turns the slope.
  EXPECT_EQ(grow_slice(h, 20).lo, 15u);
  EXPECT_EQ(grow_slice(h, 20).hi, 24u);
  // 58..62 and the filled 100 at 57 and 63.
  EXPECT_EQ(grow_slice(h, 60).lo, 57u);
  EXPECT_EQ(grow_slice(h, 60).hi, 63u);
  const auto slices = histogram_slices(two_mounds(), 100, 32, true);
  ASSERT_EQ(slices.size(), 2u);
  EXPECT_EQ(slices[0].lo, 15u);  // the highest first
  EXPECT_EQ(slices[1].lo, 57u);
  EXPECT_EQ(histogram_slices(two_mounds(), 100, 1, true).size(), 1u);
  // Over adjacent bins the bump at 25 (50 over 24) and the small peak at 41 stand out by 10.
  EXPECT_EQ(steep_maxima(h, local_maxima(h), 10), (std::vector<int>{20, 25, 41, 60}));
  EXPECT_EQ(steep_maxima(h, local_maxima(h), 100), (std::vector<int>{20, 60}));
  EXPECT_EQ(histogram_slices(two_mounds(), 10, 32, false).size(), 4u);
}

// A distance map of one point: the template of one point must descend onto it.
TEST(TemplateFit, RpropFindsTheMinimumOfAPointsDistanceMap) {
  cv::Mat image(60, 80, CV_8U, cv::Scalar(255));
  image.at<uint8_t>(20, 30) = 0;
  cv::Mat distance;
  cv::distanceTransform(image, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const std::vector<cv::Point2d> one = {{0, 0}};
  RpropParams p;
  p.iterations = 40;
  const FitResult r = rprop_fit(distance, one, {41, 29}, 4.0, p);
  EXPECT_NEAR(r.position.x, 30, 0.5);
  EXPECT_NEAR(r.position.y, 20, 0.5);
  EXPECT_LT(r.error, 0.02);
  EXPECT_GT(match_error(distance, one, {41, 29}, 4.0), 0.8);
}

// The template drawn at a known place: the fit from a few pixels off lands on it.
TEST(TemplateFit, TheHeadShoulderTemplateFindsItsOwnOutline) {
  const double ppm = template_pixels_per_metre(3.0, 525, FitParams{});
  const std::vector<cv::Point2d> points = scaled_outline(ppm);
  const cv::Point2d truth(100, 60);
  std::vector<cv::Point> drawn;
  for (const cv::Point2d& q : points) drawn.emplace_back(cv::Point(cvRound(q.x + truth.x), cvRound(q.y + truth.y)));
  cv::Mat image(200, 200, CV_8U, cv::Scalar(255));
  for (const cv::Point& q : drawn) image.at<uint8_t>(q) = 0;
  cv::Mat distance;
  cv::distanceTransform(image, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  RpropParams p;
  p.iterations = 30;
  p.initial_step = 0.03 * ppm;
  const double c = 0.04 * ppm;
  const FitResult r = rprop_fit(distance, points, truth + cv::Point2d(5, -4), c, p);
  EXPECT_NEAR(r.position.x, truth.x, 1.0);
  EXPECT_NEAR(r.position.y, truth.y, 1.0);
  EXPECT_LT(r.error, 0.05);
  EXPECT_LT(r.error, match_error(distance, points, r.start, c));
}

TEST(TemplateFit, ContourDistanceIsZeroOnTheContour) {
  const std::vector<cv::Point> square = {{10, 10}, {30, 10}, {30, 30}, {10, 30}};
  const cv::Mat d = contour_distance(square, {50, 50});
  EXPECT_FLOAT_EQ(d.at<float>(10, 20), 0);
  EXPECT_NEAR(d.at<float>(20, 20), 10, 0.01);  // the centre, 10 px from every side
  EXPECT_NEAR(d.at<float>(20, 40), 10, 0.01);
}

TEST(TemplateFit, TheFitStartsInTheMostOccupiedSection) {
  // A tall bar in the fourth of five sections (columns 60-79 of 100) and a low wide box.
  cv::Mat mask = cv::Mat::zeros(100, 100, CV_8U);
  mask(cv::Rect(62, 10, 14, 90)).setTo(255);
  mask(cv::Rect(0, 70, 60, 30)).setTo(255);
  const cv::Point2d s = start_position(mask, 5, 6);
  EXPECT_DOUBLE_EQ(s.x, 69.5);
  EXPECT_DOUBLE_EQ(s.y, 16);
}

TEST(HeadShoulderTemplate, EquationFiveSetsItsSize) {
  const FitParams f;
  // s = -52.6 ln 3 + 130.06 at 3 m; 525 / 208 px per metre per unit of s.
  EXPECT_NEAR(template_pixels_per_metre(3.0, 525, f), (-52.6 * std::log(3.0) + 130.06) * 525 / 208, 1e-9);
  EXPECT_DOUBLE_EQ(template_pixels_per_metre(0.5, 525, f), template_pixels_per_metre(1.0, 525, f));
  // Within 11% of the pinhole size (fx / d) from 2 to 7 m.
  for (double d = 2; d <= 7; d += 0.5) EXPECT_NEAR(template_pixels_per_metre(d, 525, f) / (525 / d), 1.0, 0.11) << d;
  EXPECT_GT(head_shoulder_outline().size(), 40u);
}

TEST(SliceRegions, TheAreaRuleAndProportion) {
  const RegionParams p;
  EXPECT_NEAR(max_region_area(3.0, 525, 525, p), (96882 + 40000) * std::exp(-0.561 * 3.0), 1e-6);
  EXPECT_NEAR(max_region_area(3.0, 1050, 525, p), 2 * max_region_area(3.0, 525, 525, p), 1e-6);
  Region r;
  r.mean_depth_m = 3.0;
  r.top_height_m = 1.7;
  r.box = cv::Rect(0, 0, 80, 240);
  r.area = 12000;
  EXPECT_TRUE(passes_rules(r, 525, 525, p));
  r.area = 40000;  // over the limit of about 25,430
  EXPECT_FALSE(passes_rules(r, 525, 525, p));
  r.area = 1000;  // a fragment
  EXPECT_FALSE(passes_rules(r, 525, 525, p));
  r.area = 12000;
  r.box = cv::Rect(0, 0, 180, 100);  // 1.8 wide for 1 high
  EXPECT_FALSE(passes_rules(r, 525, 525, p));
  r.box = cv::Rect(0, 0, 80, 240);
  r.top_height_m = 2.5;  // up to the ceiling: a wall, not a head
  EXPECT_FALSE(passes_rules(r, 525, 525, p));
}

TEST(SlicesModel, RoundTripsAndNamesABadField) {
  const auto dir = test::temp_dir("slices_model");
  const std::string path = (dir / "m.json").string();
  Model m;
  m.max_error = 0.2345;
  m.regions.flood_codes = 4;
  write_model(path, m);
  const Model back = read_model(path);
  EXPECT_DOUBLE_EQ(back.max_error, 0.2345);
  EXPECT_EQ(back.regions.flood_codes, 4);
  std::string text = read_file_bytes(path);
  const auto at = text.find("\"max_slices\": 32");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 16, "\"max_slices\": 33");
  try {
    parse_model(text, "m.json");
    FAIL() << "accepted max_slices 33";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("slices.max_slices"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_model("{\"format\": \"vkpeople-planview\"}", "m.json"), Error);
}

}  // namespace
}  // namespace vkp::slices
