// Where a positive window votes in the 3D mean-shift: its floor point moved along the line of
// sight to the depth actually measured in the window's middle. Windows 0.3-0.6 m in front of a
// person look much like the person's own window to RDSF (it compares histograms with each other,
// not with the window's depth), so their floor points smear each person's votes along the line of
// sight and neighbours standing shoulder to shoulder merge; the measured depth puts those votes
// back on the person.
#pragma once
#include <optional>

#include <Eigen/Core>

#include <vkpeople/geometry.hpp>
#include <vkpeople/frames.hpp>
#include "engine/geometry/projection.h"

namespace vkp::rdsf {

struct VoteOptions {
  double search_m = 1.0;         // only depths within this of the window's own depth count
  double body_half_depth_m = 0.1;  // the sensor sees the front of the body; its centre is behind
  int min_pixels = 20;           // fewer readings in the strip: keep the window's floor point
};

// The median depth of the readings in the middle third (by width) of the box's top `top_fraction`
// (sampled on a grid of at most ~32 x 64), within options.search_m of window_depth; nullopt when
// fewer than options.min_pixels.
std::optional<double> measured_depth(const DepthFrame& frame, const ImageBox& box, double top_fraction,
                                     double window_depth, const VoteOptions& options = {});

// The floor point on the floor ray from the camera's foot through floor_point at which a point
// `lift` above the floor has camera-frame depth z. Returns floor_point when the ray is parallel
// to the image plane or when that point would be at or behind the camera's foot.
Eigen::Vector3d floor_point_at_depth(const FloorPlane& ground, const Eigen::Vector3d& floor_point, double lift,
                                     double z);

}  // namespace vkp::rdsf
