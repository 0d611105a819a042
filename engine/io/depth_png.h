// 16-bit depth PNGs in millimetres (0 = no reading), the sensors' native format.
#pragma once
#include <string>

#include "engine/core/depth_frame.h"

namespace vkp {

// Reads a single-channel 16-bit PNG; its size must match the camera's width and height.
DepthFrame read_depth_png(const std::string& path, const Intrinsics& camera);

// Writes depth (metres) as millimetres rounded, 0 for no reading or beyond 65.535 m; atomically.
void write_depth_png(const std::string& path, const DepthFrame& frame);

}  // namespace vkp
