// Seed 002's segmentation (eqs. 17-30) and head-shoulder verification (eqs. 31-43) on hand-made
// inputs: two boxes at different depths give two segments at their columns and disparities; two
// bodies side by side at one depth split at the valley between them; a blob far smaller than a
// person does not pass T_d; the floor cut removes the floor and keeps a person's feet above the
// cut; a drawn head-shoulder silhouette is verified and a rectangle of its size is not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "engine/stereo/yd_plane.h"
#include "engine/stereo_segments/head_shoulder.h"
#include "engine/stereo_segments/segmentation.h"
#include "engine/stereo_segments/stereo_segmenter.h"
#include "kernels_cpu/disparity_floor_cut.h"
#include "test_support.h"
#include "yd_test_inputs.h"

namespace vkp {
namespace {

const ImageShape kImage{640, 480};

struct Box {
  int col0, col1, row0, row1;
  double disparity;
};

std::vector<uint16_t> boxes_map(const std::vector<Box>& boxes) {
  std::vector<uint16_t> d(kImage.pixels(), 0);
  for (const Box& b : boxes)
    for (int y = b.row0; y <= b.row1; ++y)
      for (int x = b.col0; x <= b.col1; ++x)
        d[static_cast<size_t>(y) * kImage.width + x] = static_cast<uint16_t>(std::lround(16 * b.disparity));
  return d;
}

std::vector<seg::YdSegment> segments_of(const std::vector<uint16_t>& map, const YdParams& params) {
  YdPlaneBuilder builder(test::cpu_backend(), kImage, params, yd_plane_shape(kImage.width, 64, 4));
  YdPlane plane = builder.build(map);
  return seg::segment_yd_plane(plane, params);
}

TEST(StereoSegments, TwoBoxesAtTwoDepthsGiveTwoSegmentsNearFirst) {
  const YdParams params = test::yd_test_params(kImage);
  const auto found = segments_of(boxes_map({{150, 210, 150, 400, 20}, {400, 440, 180, 400, 12}}), params);
  for (const seg::YdSegment& s : found)
    std::printf("segment columns %d-%d (peak %d), bins %d-%d, d* %.2f, edge H_d/T_d %.2f\n", s.col_lo, s.col_hi,
                s.column, s.bin_lo, s.bin_hi, s.d_star, s.edge_ratio);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_NEAR((found[0].col_lo + found[0].col_hi) / 2.0, 180, 8);
  EXPECT_NEAR(found[0].d_star, 20, 0.3);
  EXPECT_NEAR((found[1].col_lo + found[1].col_hi) / 2.0, 420, 8);
  EXPECT_NEAR(found[1].d_star, 12, 0.3);
  for (const seg::YdSegment& s : found) {
    EXPECT_LE(s.bin_lo, std::lround(s.d_star * 4));
    EXPECT_GE(s.bin_hi, std::lround(s.d_star * 4));
  }
  // The nearer box's columns cover it and stay within 0.4 w_b of its peak (eq. 24).
  EXPECT_LE(found[0].col_lo, 155);
  EXPECT_GE(found[0].col_hi, 205);
  EXPECT_GE(found[0].col_lo, 180 - std::lround(0.6 * params.body_width_px(found[0].d_k)));
}

TEST(StereoSegments, TwoBodiesSideBySideSplitAtTheValley) {
  const YdParams params = test::yd_test_params(kImage);
  // w_b(16) = 61 px: two bodies 45 px wide, 10 px apart, at the same depth.
  const auto found = segments_of(boxes_map({{250, 294, 160, 400, 16}, {305, 349, 160, 400, 16}}), params);
  ASSERT_EQ(found.size(), 2u);
  const auto& left = found[0].column < found[1].column ? found[0] : found[1];
  const auto& right = found[0].column < found[1].column ? found[1] : found[0];
  EXPECT_NEAR((left.col_lo + left.col_hi) / 2.0, 272, 10);
  EXPECT_NEAR((right.col_lo + right.col_hi) / 2.0, 327, 10);
  EXPECT_LE(left.col_hi, 305);
  EXPECT_GE(right.col_lo, 294);
}

TEST(StereoSegments, TdRejectsABlobFarSmallerThanAPerson) {
  const YdParams params = test::yd_test_params(kImage);
  EXPECT_TRUE(segments_of(boxes_map({{300, 309, 250, 259, 20}}), params).empty());
  // The same disparity over a person's area passes.
  EXPECT_EQ(segments_of(boxes_map({{300, 360, 150, 400, 20}}), params).size(), 1u);
}

// A level rig 1.375 m up: the floor's disparity at every row below the horizon, and a body 4 m
// away standing on it.
TEST(StereoSegments, FloorCutRemovesTheFloorAndKeepsFeetAboveTheCut) {
  const YdParams params = test::yd_test_params(kImage);
  const double f = params.fx, cy = params.cy, h = params.rig_height_m(), fb = params.k1();
  std::vector<uint16_t> d(kImage.pixels(), 0);
  for (int y = static_cast<int>(cy) + 2; y < kImage.height; ++y)
    for (int x = 0; x < kImage.width; ++x)
      d[static_cast<size_t>(y) * kImage.width + x] = static_cast<uint16_t>(std::lround(16 * fb * (y - cy) / (f * h)));
  const double z = 4.0;
  auto row_at_height = [&](double height) { return cy + (h - height) * f / z; };
  const int foot = static_cast<int>(std::floor(row_at_height(0)));
  for (int y = static_cast<int>(row_at_height(1.7)); y <= foot; ++y)
    for (int x = 300; x < 330; ++x) d[static_cast<size_t>(y) * kImage.width + x] = static_cast<uint16_t>(std::lround(16 * fb / z));
  const DisparityFloorCutParams p = seg::floor_cut_params(
      Intrinsics{f, f, (kImage.width - 1) / 2.0, cy, kImage.width, kImage.height}, params.baseline_m, params.floor, 0.12);
  std::vector<uint16_t> out(d.size());
  cpu::disparity_floor_cut(d, p, out);
  int floor_left = 0;
  for (int y = 0; y < kImage.height; ++y)
    for (int x = 0; x < kImage.width; ++x)
      if ((x < 300 || x >= 330) && out[static_cast<size_t>(y) * kImage.width + x] != 0) ++floor_left;
  EXPECT_EQ(floor_left, 0);
  auto kept = [&](double height) { return out[static_cast<size_t>(std::lround(row_at_height(height))) * kImage.width + 315] != 0; };
  EXPECT_TRUE(kept(0.16));  // the ankle, above the cut
  EXPECT_TRUE(kept(1.0));
  EXPECT_FALSE(kept(0.06));  // the sole, below it
}

// The template drawn at w_b(d) with a body below it, as a mask and as a bright figure in the view.
struct Drawn {
  cv::Mat mask, view;
};

Drawn draw(const std::vector<cv::Point>& outline) {
  Drawn d{cv::Mat::zeros(kImage.height, kImage.width, CV_8U), cv::Mat(kImage.height, kImage.width, CV_8U, cv::Scalar(60))};
  cv::fillPoly(d.mask, std::vector<std::vector<cv::Point>>{outline}, 255);
  d.view.setTo(200, d.mask);
  return d;
}

std::vector<cv::Point> silhouette(double wb, cv::Point2d crown, int bottom) {
  std::vector<cv::Point> p;
  p.emplace_back(static_cast<int>(std::lround(crown.x - 0.5 * wb)), bottom);
  for (const cv::Point2d& c : seg::head_shoulder_template())
    p.emplace_back(static_cast<int>(std::lround(crown.x + c.x * wb)), static_cast<int>(std::lround(crown.y + c.y * wb)));
  p.emplace_back(static_cast<int>(std::lround(crown.x + 0.5 * wb)), bottom);
  return p;
}

TEST(StereoSegments, HeadShoulderSilhouetteIsVerifiedAndARectangleIsNot) {
  const YdParams params = test::yd_test_params(kImage);
  const double d = 16, wb = params.body_width_px(d);
  const cv::Point2d crown(320, 170);
  const int bottom = 170 + static_cast<int>(1.7 * d / params.baseline_m);
  const Drawn person = draw(silhouette(wb, crown, bottom));
  const seg::Verification yes =
      seg::verify_head_shoulder(person.mask, seg::canny_edges(person.view, {}), d, crown.x, params);
  const int half = static_cast<int>(std::lround(wb / 2));
  const Drawn box = draw({{320 - half, 170}, {320 + half, 170}, {320 + half, bottom}, {320 - half, bottom}});
  const seg::Verification no = seg::verify_head_shoulder(box.mask, seg::canny_edges(box.view, {}), d, crown.x, params);
  std::printf("head-shoulder silhouette: N_k %.3f (%s); rectangle: N_k %.3f (%s)\n", yes.score,
              yes.accepted ? "accepted" : yes.rejected_by.c_str(), no.score,
              no.accepted ? "accepted" : no.rejected_by.c_str());
  EXPECT_TRUE(yes.accepted);
  EXPECT_GT(yes.score, 0.8);
  EXPECT_NEAR(yes.head_column, crown.x, 2);
  EXPECT_FALSE(no.accepted);
  EXPECT_LT(no.score, 0.5);
}

TEST(StereoSegments, ARegionReachingAboveTheHeightLimitIsRejected) {
  const YdParams params = test::yd_test_params(kImage);
  const double d = 16, wb = params.body_width_px(d);
  const Drawn person = draw(silhouette(wb, {320, params.row_limit(d) - 20}, 420));
  const seg::Verification v = seg::verify_head_shoulder(person.mask, seg::canny_edges(person.view, {}), d, 320, params);
  EXPECT_FALSE(v.accepted);
  EXPECT_EQ(v.rejected_by, "height limit");
}

}  // namespace
}  // namespace vkp
