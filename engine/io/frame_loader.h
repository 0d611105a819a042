// One entry point from a path on the command line to a depth frame with its camera.
#pragma once
#include <optional>
#include <string>

#include "engine/core/depth_frame.h"

namespace vkp {

// .pcd: read, camera from camera_path if given, else recovered from the points (said on
// stderr). .png: needs camera_path. Anything else: Error naming the file.
DepthFrame load_depth_frame(const std::string& path, const std::optional<std::string>& camera_path);

}  // namespace vkp
