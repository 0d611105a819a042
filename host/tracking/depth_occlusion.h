// Whether a person standing at a floor point would be hidden from a depth camera in this frame:
// outside its image, or behind nearer readings where the person's upper body would be. A track
// whose person is hidden is occluded, not missed, and the tracker keeps it longer.
#pragma once
#include <vkpeople/frames.hpp>

#include "host/tracking/track_frame.h"

namespace vkp::tracking {

struct OcclusionOptions {
  double probe_height_m = 1.2;  // where on the body to look: the chest of an adult
  double margin_m = 0.3;        // readings this much nearer than the person hide it
  int patch_px = 5;             // the probe's square patch of pixels
};

// True when the floor point (tracking frame) projects outside the frame, or most readings of
// the patch around its probe are nearer than the probe by the margin. The frame must carry its
// intrinsics; it and `frame` must outlive the call.
bool hidden_from(const DepthFrame& depth, const TrackFrame& frame, const Eigen::Vector2d& floor_point,
                 const OcclusionOptions& options = {});

}  // namespace vkp::tracking
