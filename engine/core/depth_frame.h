// A depth frame as every detector sees it: metres per pixel, NaN where the sensor gave nothing.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/geometry/intrinsics.h"

namespace vkp {

struct DepthFrame {
  int width = 0;
  int height = 0;
  std::vector<float> depth_m;     // row-major, width*height; NaN or 0 = no reading
  std::vector<uint8_t> rgb;       // optional: row-major 3 bytes per pixel (R, G, B), empty if absent
  std::optional<Intrinsics> camera;
  std::string source;             // file the frame came from, for messages and outputs

  float at(int x, int y) const { return depth_m[static_cast<size_t>(y) * width + x]; }
  bool has_rgb() const { return !rgb.empty(); }
};

// An organized point cloud (PCD): x y z per pixel in the camera frame, NaN = no reading.
struct OrganizedCloud {
  int width = 0;
  int height = 0;
  std::vector<float> x, y, z;     // width*height each
  std::vector<uint8_t> rgb;       // optional, 3 bytes per point
  std::string source;
};

}  // namespace vkp
