// Whether a camera's focal lengths are ones a camera can have for its image: at least 5 % of the
// image's longer side (a field of view under about 169°; fisheyes are near 30 %) and at most
// 100 times it. Outside that the detectors' windows degenerate (a raster scan of near-endless
// tiny windows, or none), so readers refuse such cameras where they read them.
#pragma once
#include <string>

#include <vkpeople/geometry.hpp>

namespace vkp {

// "" when fx and fy are plausible for width x height, else why not.
std::string implausible_focal_length(const Intrinsics& k);

}  // namespace vkp
