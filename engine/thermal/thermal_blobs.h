// From the filter bank's image to people: the warm mask (filtered value >= the rules' threshold,
// closed), its 8-connected blobs, blobs wider than a person cut at the valleys of their column
// profile, and the shape and size tests on each piece. Host work on the downloaded filtered image.
#pragma once
#include <span>
#include <vector>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "engine/thermal/thermal_model.h"

namespace vkp::thermal {

struct WarmBlob {
  ImageBox box;        // tight box of its warm pixels, pixels
  double score = 0;    // mean filtered value of its warm pixels / 255
  int pixels = 0;
  bool split = false;  // cut from a wider blob
};

// The column ranges [begin, end) a blob splits into, from its column profile (warm pixels per
// column of its upper half): cut at every valley lower than `valley` x the lower of the peaks
// on either side. One range (the whole) when there is no such valley.
std::vector<std::pair<int, int>> profile_cuts(std::span<const int> profile, double valley);

// The people the rules find in `response` (shape.pixels() floats).
std::vector<WarmBlob> warm_people(std::span<const float> response, const ImageShape& shape, const BlobRules& rules);

}  // namespace vkp::thermal
