// Seed 002's head-shoulder verification (sec. 3.3, eqs. 31-43) of one segmented region: the head
// and shoulder sums and the minimum size (eqs. 31-32), the head's centre and width (eqs. 33-35),
// the evidence image E = min(blurred contour band, blurred Canny edges) (eqs. 36-39), and the
// 12-point head-shoulder polygon scaled, shifted and deformed onto E (eqs. 40-43).
#pragma once
#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/stereo/yd_params.h"

namespace vkp::seg {

// The normalised template (Fig. 5a), in body widths w_b with the crown of the head at (0, 0), y to
// the right, z down; c1-c2 the left shoulder, c3-c10 the head and neck, c11-c12 the right
// shoulder. From adult proportions at dw = 0.46 m (the shoulder breadth): head 0.4 w_b wide
// (the seed's h_w) and 0.5 w_b (0.23 m) to the chin, neck 0.24 w_b wide, the neck's base 0.6 w_b
// and the shoulder point 0.74 w_b (0.34 m) below the crown, the arm's side at +-0.5 w_b.
const std::array<cv::Point2d, 12>& head_shoulder_template();

struct VerificationOptions {
  double head_height_m = 0.25;   // H_h (eq. 31)
  // S_h = fill x h_w x H_h (the head's area in 3D, with h_w = 0.4 dw); T_h = k3 k2^2 S_h d^2.
  double head_fill = 0.785;      // an ellipse in its box
  double k3 = 0.5;
  // Eq. 32 compares the region's area with S_b's image area times this (S_b from the
  // segmentation's options): below it the region is too small to be a person.
  double min_area_fraction = 0.25;
  double silhouette_area_m2 = 0.5865;  // S_b (segmentation.h: fill x height x dw)
  int match_window = 11;         // W_s, the matcher's block: the band is ks = W_s / 2 dilations wide
  double blur_fraction = 0.1;    // l_k = 0.1 w_b box blurs (eqs. 37-38)
  double canny_low = 30, canny_high = 90;
  double threshold = 0.5;        // T_m
  std::array<double, 2> gammas = {1.0, 1.2};  // eq. 40
};

struct Verification {
  bool accepted = false;     // N_k > T_m and every size condition held
  double score = 0;          // N_k (eq. 43); 0 when a size condition failed first
  // "" when accepted; else the condition that failed: "size" (eq. 32), "height limit" (the
  // region reaches above HL, eq. 5), "head sums" (eq. 31), "head width" (eq. 35), "template" (eq. 43)
  std::string rejected_by;
  int z_top = -1;            // the region's first row (eq. 31)
  double head_column = 0;    // y*_{k,h} (eq. 34)
  double gamma = 0;          // the best scale
  std::vector<cv::Point2d> polygon;  // the best deformed template's control points, image pixels
};

// The left view's Canny edges as 0/1 bytes (M of eq. 38), once per frame.
cv::Mat canny_edges(const cv::Mat& left_gray, const VerificationOptions& options);

// Verifies the region `mask` (CV_8U, the whole image, nonzero = O*_k) of a segment with centre
// disparity d_k and centre column y_star against `edges` (canny_edges of the left view).
Verification verify_head_shoulder(const cv::Mat& mask, const cv::Mat& edges, double d_k, double y_star,
                                  const YdParams& params, const VerificationOptions& options = {});

}  // namespace vkp::seg
