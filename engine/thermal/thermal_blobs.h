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

// The warm blobs of `response` (shape.pixels() floats) and the pieces wider ones split into, before
// the shape tests: what the mask rules (threshold, grow, close_px, min_height, max_width_ratio,
// split_valley) make of the image.
std::vector<WarmBlob> warm_candidates(std::span<const float> response, const ImageShape& shape, const BlobRules& rules);

// The shape and size tests of one candidate (min_height, aspect, fill).
bool shaped_like_a_person(const WarmBlob& b, const ImageShape& shape, const BlobRules& rules);

// The candidates that pass the shape tests: the people the rules find.
std::vector<WarmBlob> warm_people(std::span<const float> response, const ImageShape& shape, const BlobRules& rules);

}  // namespace vkp::thermal
