// Seed 003's classification of a region: the distance transform of its contour, and the
// head-shoulder template moved over it by RPROP to the position of least matching error, as the
// Perfect Match localisation does (each template point's error 1 - c^2 / (c^2 + D^2), D its
// distance to the contour).
#pragma once
#include <vector>

#include <opencv2/core.hpp>

namespace vkp::slices {

// The distance of every pixel of a `size` image to the nearest pixel of `contour` (drawn as a
// closed polyline one pixel wide): OpenCV's exact Euclidean distance transform, CV_32F.
cv::Mat contour_distance(const std::vector<cv::Point>& contour, cv::Size size);

// The mean of 1 - c^2 / (c^2 + D^2) over the template points placed at `at` (D sampled
// bilinearly; points outside the map count 1), and its gradient with respect to `at` when
// `gradient` is given.
double match_error(const cv::Mat& distance, const std::vector<cv::Point2d>& points, cv::Point2d at, double c,
                   cv::Point2d* gradient = nullptr);

struct RpropParams {
  int iterations = 15;
  double initial_step = 2;  // pixels
  double max_step = 10;
  double min_step = 0.05;
  double grow = 1.2;   // RPROP's eta+
  double shrink = 0.5;  // RPROP's eta-
};

struct FitResult {
  cv::Point2d start;
  cv::Point2d position;  // where the descent ended: the head's centre for a person
  double error = 1;      // match_error there
};

// iRprop- on the template's position: each coordinate moves against its gradient's sign by a
// step of its own, grown while the sign holds and shrunk (without a move) when it flips.
FitResult rprop_fit(const cv::Mat& distance, const std::vector<cv::Point2d>& points, cv::Point2d start, double c,
                    const RpropParams& params);

// Where the fit starts in a region's mask (CV_8U, nonzero = region): the mask's columns cut into
// `sections` equal vertical sections, the one holding the most region pixels, at its centre
// column and head_radius_px below the section's topmost region pixel.
cv::Point2d start_position(const cv::Mat& mask, int sections, double head_radius_px);

// The same start in every section that holds more region pixels than each of its neighbours
// (a plateau counts once, at its first section), the most occupied first: one start per person
// of a region that holds several side by side.
std::vector<cv::Point2d> start_positions(const cv::Mat& mask, int sections, double head_radius_px);

}  // namespace vkp::slices
