// Reads organized PCD files (v0.7: ascii, binary, binary_compressed) into a cloud.
#pragma once
#include <string>

#include "engine/core/depth_frame.h"

namespace vkp {

// Fields x y z (type F, size 4) are required; rgb (F or U, size 4) or rgba (U, size 4) is
// optional; any other field is skipped. Throws Error naming the file on anything truncated,
// malformed or inconsistent (e.g. POINTS != WIDTH*HEIGHT, an unorganized cloud).
OrganizedCloud read_pcd(const std::string& path);

// The cloud's z as a depth frame (NaN where any coordinate is NaN or infinite, or z <= 0),
// colour copied; no camera.
DepthFrame depth_from_cloud(const OrganizedCloud& cloud);

}  // namespace vkp
