// Parameters of the block-matching kernels (engine/kernels/backend.h, "stereo: block matching"), and the
// project's defaults: the ones docs/methods/stereo_block_matching.md justifies and the accuracy
// test holds against OpenCV's StereoBM on every Middlebury pair.
#pragma once
#include <cstdint>
#include <string>

#include "engine/kernels/image_layout.h"

namespace vkp {

// What two windows are compared by. Sad: sum of absolute differences of the prefiltered images
// (stereo_prefilter, values 0..2*cap). Census: Hamming distance of census codes
// (census_transform, engine/kernels/census.h), summed over the window.
enum class MatchCost : uint32_t { Sad = 0, Census = 1 };

std::string to_string(MatchCost cost);
// "sad" or "census"; throws Error naming `what` otherwise.
MatchCost match_cost_from_string(const std::string& text, const std::string& what);

// Limits that keep every window cost in 16 bits: block^2 * max pixel cost (2*31 for SAD,
// kCensusBits for census) < 65536, and a per-pixel cost array the shader can hold.
constexpr int kMaxBlock = 31;
constexpr int kMaxPrefilterCap = 31;
constexpr int kMaxDisparities = 256;

struct BlockMatchParams {
  ImageShape shape;
  int max_disparity = 64;       // candidates d = 0 .. max_disparity-1 pixels
  int block = 11;               // odd window side, 3..kMaxBlock
  MatchCost cost = MatchCost::Sad;
  // A winner c is rejected (0) when a candidate more than 1 px from it costs <= c*(100+u)/100.
  int uniqueness_percent = 5;
  // Sad only: a window whose sum of |prefiltered - cap| is below this is too flat to match (0).
  int texture_threshold = 0;
  int prefilter_cap = 31;       // Sad only: the cap the prefiltered images were made with
  bool subpixel = true;         // parabola through the costs at d-1, d, d+1 (4 fractional bits)
  bool right_view = false;      // the map of the right view (matching x to x + d in the left)
};

// The defaults `vkpeople disparity` and the accuracy test use; only max_disparity varies.
BlockMatchParams default_block_match_params(const ImageShape& shape, int max_disparity);

// The left-right check: a left disparity is kept when the right map, at the pixel it points
// to, agrees within this many 1/16 px (OpenCV's disp12MaxDiff = 1 px).
constexpr int kDefaultLrMaxDiff16 = 16;

struct DisparityToDepthParams {
  ImageShape shape;
  double fx_baseline = 0;  // fx (px) * baseline (m): z = fx_baseline / d
};

}  // namespace vkp
