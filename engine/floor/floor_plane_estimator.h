// Finds the floor in one depth frame, with no help from the user: RANSAC over a grid of
// back-projected pixels with local normals, for planes below the camera whose normal is near the
// image's up direction, each refined by weighted least squares; then, from the best-supported,
// down to any well-supported plane lying below it (a table top or a box top is parallel to the
// floor but higher). See docs/methods/floor_plane.md.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>

#include <string>

#include <vkpeople/geometry.hpp>
#include <vkpeople/frames.hpp>
#include "engine/floor/depth_samples.h"
#include "engine/floor/plane_band.h"

namespace vkp {

struct FloorPlaneOptions {
  // About this many pixels are sampled on a grid (step 6 at 640x480, 2 at 176x144): a floor
  // seen in a twentieth of the image still holds hundreds of points, and over 20 noise draws of
  // a ray-cast room the camera height spreads by 0.2-0.5 cm; 4x more halves that at 4x the time.
  int target_samples = 9600;
  // Random triples tried. They are drawn among samples whose own normal is in the cone below,
  // the second and third within a quarter of the image of the first, so a floor that covers a
  // third of those samples is hit by about one triple in 10.
  int hypotheses = 300;
  // The floor's normal must lie within this angle of the image's up direction (-y): a level
  // camera sees it at 0, one looking down by t at t, and a wall facing a camera tilted up by u at
  // 90 - u. 50 deg keeps floors for tilts up to 50 deg and rejects walls for tilts up to 40 deg up.
  double max_angle_from_up_deg = 50;
  // A plane needs this fraction of the samples as support to count as a surface at all. A
  // camera tilted up 5 deg over five_people sees the floor only between legs, in 4% of its
  // samples; a plane through no real surface gathers next to no support (normals disagree).
  double min_support = 0.015;
  // A plane lying below the best-supported one (90% of its supporters 5 cm or more under it) wins
  // when it has at least this fraction of the best one's support: a floor seen in a quarter of
  // the area of a big table in front of it still beats the table.
  double rival_support = 0.2;
  // Distinct planes (apart by more than 10 deg or 10 cm) carried from RANSAC into refinement.
  int candidates = 8;
  InlierBand band;
  uint64_t seed = 0x5eed'f100'4u;  // fixed: the same frame always gives the same plane
};

struct FloorPlaneEstimate {
  FloorPlane plane;        // unit normal up, plane[3] = camera height
  std::size_t inliers = 0;  // sampled points on the plane
  std::size_t support = 0;  // of those, the ones whose local normal agrees with it
  std::size_t samples = 0;  // sampled points with a reading
  int grid_step = 1;        // pixels between samples
  double rms_m = 0;         // rms distance of the supporters from the plane

  double inlier_fraction() const { return samples ? static_cast<double>(inliers) / samples : 0.0; }
};

// The floor of frame (which must carry its camera), or nullopt when no plane qualifies.
std::optional<FloorPlaneEstimate> estimate_floor_plane(const DepthFrame& frame, const FloorPlaneOptions& options = {});
// The same on points already sampled (the tracker samples once per frame for both steps).
std::optional<FloorPlaneEstimate> estimate_floor_plane(const DepthSamples& samples, const FloorPlaneOptions& options);

// The floor in a stereo rig's disparity map: its depth (computed on the host, z = f B / d, stored as
// float) through estimate_floor_plane; `source` names the map in the frame's messages.
std::optional<FloorPlane> floor_in_disparity(const DisparityMap& disparity, const StereoRig& rig, const std::string& source);

// The camera the estimator uses for a frame; Error naming the frame when it has none.
PinholeCamera frame_camera(const DepthFrame& frame);

}  // namespace vkp
