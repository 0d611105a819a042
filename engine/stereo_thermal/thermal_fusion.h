// Seed 002's fusion (eqs. 64-66): a stereo segment is a person when, projected into the thermal
// image, it covers enough of the area a person at its distance would (Sp / St >= eta1) and enough
// of what it covers is warm like a person (Sf / Sp >= eta2). This rejects human-shaped things at
// room temperature (the seed's box-on-box) and, because a warm thing must also be a segment, warm
// radiators and monitors create no people.
#pragma once
#include <span>
#include <vector>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "engine/stereo_segments/stereo_segmenter.h"

namespace vkp::fusion {

// One pixel of a segment in the left view and its disparity (px).
struct SegmentPixel {
  int x = 0, y = 0;
  float disparity = 0;
};

// A segment's mask pixels with their disparity in the map it was cut from.
std::vector<SegmentPixel> segment_pixels(const seg::StereoSegment& segment, const DisparityMap& disparity);

struct FusionParams {
  double eta1 = 0.3;  // Sp / St
  double eta2 = 0.3;  // Sf / Sp
  // S_b of eq. 65: the mean frontal area of a person's image in 3D (m^2); k_w is folded into it.
  double person_area_m2 = 0.55;
  double warm = 128;  // a thermal pixel is a thermal feature where the filter bank gives at least this
};

struct FusionEvidence {
  double sp = 0;   // thermal pixels the segment covers (eq. 64's S_p)
  double st = 0;   // thermal pixels a person at the segment's distance covers (eq. 65's S_t)
  double sf = 0;   // covered pixels that are warm (eq. 66's S_f)
  double depth_m = 0;  // the segment's median depth in the thermal frame (eq. 65's x_t)
  bool kept = false;
  double coverage() const { return st > 0 ? sp / st : 0; }
  double warmth() const { return sp > 0 ? sf / sp : 0; }
};

// `filtered`: the thermal filter bank's image of the frame's thermal image (thermal camera's
// pixels, 0..255). Pixels without a disparity are skipped.
FusionEvidence fuse_segment(std::span<const SegmentPixel> segment, const StereoRig& rig, const ThermalCamera& thermal,
                            std::span<const float> filtered, const FusionParams& params);

}  // namespace vkp::fusion
