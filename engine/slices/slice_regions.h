// Seed 003's regions of interest from the slice masks: each slice's contours, a flood fill over
// the depth codes from the centre of each contour's box (recovering the parts of an object that
// fell in other slices), cut at the floor, and the proportion and area rules.
#pragma once
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "engine/slices/slices_model.h"

namespace vkp::slices {

struct Region {
  int slice = 0;                // the slice whose contour seeded it
  cv::Point seed;               // the flood fill's seed pixel
  cv::Rect box;                 // image box of its pixels
  cv::Mat mask;                 // box.size() CV_8U, 255 = the region's pixels
  int area = 0;                 // pixels
  double mean_depth_m = 0;      // d of the area rule and of eq. 5
  double top_height_m = 0;      // its highest pixel above the floor
  bool kept = false;            // passed the proportion and area rules
};

// The area rule's limit in pixels at depth d for a camera of focal lengths fx, fy.
double max_region_area(double depth_m, double fx, double fy, const RegionParams& p);

// The proportion and area rules, the smallest area a region may have, and its top's height band.
bool passes_rules(const Region& r, double fx, double fy, const RegionParams& p);

// Each pixel's height above the floor (CV_32F, NaN without a reading).
cv::Mat pixel_heights(const DepthFrame& depth, const FloorPlane& floor);

// The regions of a frame. codes: CV_8U depth codes; masks: CV_32S slice bits (bit k = slice k of
// `slices` count); heights: pixel_heights. Regions are disjoint: a pixel that one flood fill took
// is not taken again, and a contour whose seed is already taken seeds nothing.
std::vector<Region> slice_regions(const DepthFrame& depth, const cv::Mat& codes, const cv::Mat& masks, int slices,
                                  const cv::Mat& heights, const RegionParams& p);

}  // namespace vkp::slices
