// Camera files (OpenCV FileStorage YAML or JSON): fx fy cx cy width height, or camera_matrix.
#pragma once
#include <string>

#include "engine/intrinsics.h"

namespace vkp {

// Accepts top-level fx fy cx cy width height, or OpenCV's camera_matrix (3x3) with
// image_width/image_height (or width/height). Throws Error naming the file and the key.
Intrinsics read_camera_file(const std::string& path);

// Writes fx fy cx cy width height (YAML or JSON by extension), atomically.
void write_camera_file(const std::string& path, const Intrinsics& k);

}  // namespace vkp
