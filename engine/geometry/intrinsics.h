// Pinhole intrinsics of a depth camera (the camera file's fx fy cx cy width height).
#pragma once

namespace vkp {

struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};

}  // namespace vkp
