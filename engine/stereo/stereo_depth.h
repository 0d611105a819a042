// A disparity map as a DepthFrame, so the depth detectors run on a stereo head: the
// disparity_to_depth kernel with the rig's fx * baseline (engine/geometry/camera.h StereoRig).
#pragma once
#include "engine/kernels/backend.h"
#include <vkpeople/geometry.hpp>
#include <vkpeople/frames.hpp>
#include "engine/stereo/stereo_image.h"

namespace vkp {

// depth = fx * baseline / d in metres, 0 where the map has no match; camera = the rig's left
// camera. Throws Error when the map's size is not the rig's or the baseline is not positive.
DepthFrame stereo_depth_frame(Backend& backend, const DisparityMap& disparity, const StereoRig& rig);

}  // namespace vkp
