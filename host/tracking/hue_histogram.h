// A person's colour as seed 003 tracks it: the normalised histogram of the hue (HSV) of the
// colour pixels of its region, so that the region's size does not count, only the share of each
// colour; two regions differ by the sum of the absolute differences of their bins (0..2).
#pragma once
#include <vector>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

namespace vkp::tracking {

struct HueOptions {
  int bins = 32;
  double depth_band_m = 0.4;    // the region: box pixels whose depth is this close to the person's
  double min_saturation = 0.15;  // greys and near-blacks have no hue worth comparing
  double min_value = 0.1;
  int min_pixels = 30;          // fewer coloured pixels: no histogram
};

// The histogram of the region of `box` within depth_band_m of `depth_m` in a frame with
// registered colour (DepthFrame::rgb); empty when the frame has no colour or the region too few
// coloured pixels.
std::vector<float> hue_histogram(const DepthFrame& frame, const ImageBox& box, double depth_m,
                                 const HueOptions& options = {});

// A track's colour following what it sees: memory · track + (1 − memory) · seen per bin; the
// seen histogram itself where the track has none yet; unchanged where nothing was seen.
void follow_hue(std::vector<float>& track, const std::vector<float>& seen, double memory);

// Sum of |a_i - b_i| over the bins: 0 for the same colours, 2 for none in common.
double hue_difference(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace vkp::tracking
