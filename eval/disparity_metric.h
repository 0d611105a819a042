// How good a disparity map is against ground truth, and the Middlebury pairs that have truth:
// the one metric every stereo check and document in vkpeople uses (../shared/data/README.md).
#pragma once
#include <string>
#include <vector>

#include "engine/stereo/stereo_image.h"

namespace vkp {

// True disparity in pixels per pixel of the left view; 0 = unknown.
struct DisparityTruth {
  ImageShape shape;
  std::vector<float> disparity;
};

struct DisparityScore {
  size_t scored = 0;   // pixels with known truth outside the border
  size_t missing = 0;  // of those, no disparity (0)
  size_t wrong = 0;    // of those, a disparity off by more than the tolerance
  double bad_fraction() const { return scored == 0 ? 0.0 : static_cast<double>(missing + wrong) / scored; }
};

// README metric: over pixels with known truth, leaving out a `border`-pixel frame, the fraction
// missing or off by more than `tolerance_px`. A missing disparity counts as bad, so a sparse map
// cannot look good. Throws Error when the sizes differ.
constexpr int kMetricBorder = 10;
constexpr double kMetricTolerancePx = 1.0;
DisparityScore score_disparity(const DisparityMap& map, const DisparityTruth& truth, int border = kMetricBorder,
                               double tolerance_px = kMetricTolerancePx);

// One Middlebury pair with its truth for the left view.
struct MiddleburyPair {
  std::string name;     // "tsukuba", "venus", "teddy"
  StereoPair views;
  DisparityTruth truth;
  int max_disparity;    // the README's disparity range for OpenCV (16, 32, 64)
  int opencv_block;     // the README's StereoBM block size (21, 21, 15)
};

// The three pairs the README lists, by name.
const std::vector<std::string>& middlebury_pair_names();

// Reads middlebury/<name>/ under data_dir: the views as 8-bit grey and the truth divided by its
// scale (tsukuba 16, venus 8, teddy 4). Throws Error naming the file when one is missing.
MiddleburyPair load_middlebury_pair(const std::string& data_dir, const std::string& name);

}  // namespace vkp
