#include "sim/synthetic_depth.h"

#include <cmath>
#include <limits>
#include <random>

namespace vkp {

DepthFrame synthetic_depth_frame(int width, int height, uint64_t seed) {
  DepthFrame f;
  f.width = width;
  f.height = height;
  f.source = "synthetic-" + std::to_string(width) + "x" + std::to_string(height) + "-seed" + std::to_string(seed);
  const double focal = 525.0 * width / 640.0;
  f.camera = Intrinsics{focal, focal, (width - 1) / 2.0, (height - 1) / 2.0, width, height};
  f.depth_m.resize(static_cast<size_t>(width) * height);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  struct Body { float u0, u1, v0, z; };
  Body bodies[4];
  for (auto& b : bodies) {
    b.u0 = unit(rng) * 0.8f;
    b.u1 = b.u0 + 0.05f + unit(rng) * 0.15f;
    b.v0 = 0.1f + unit(rng) * 0.3f;
    b.z = 1.0f + unit(rng) * 5.0f;
  }
  const float camera_height = 1.2f, wall = 6.5f;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float u = static_cast<float>(x) / width, v = static_cast<float>(y) / height;
      // Floor seen by a level camera: z = h * f / (y - cy) below the horizon.
      const float dy = static_cast<float>(y - (height - 1) / 2.0);
      float z = dy > 0 ? std::min(wall, camera_height * static_cast<float>(focal) / dy) : wall;
      for (const auto& b : bodies)
        if (u >= b.u0 && u < b.u1 && v >= b.v0 && b.z < z) z = b.z + 0.05f * std::sin(20.0f * u);
      const float r = unit(rng);
      if (r < 0.03f) z = std::numeric_limits<float>::quiet_NaN();  // sensor hole
      else if (r < 0.04f) z = 0.0f;                                // no reading
      else if (r < 0.045f) z = 8.0f + 4.0f * unit(rng);             // beyond the last bin
      else if (r < 0.047f) z = -1.0f;                              // invalid
      else if (r < 0.048f) z = std::numeric_limits<float>::infinity();
      else z += 0.01f * (unit(rng) - 0.5f);
      f.depth_m[static_cast<size_t>(y) * width + x] = z;
    }
  }
  return f;
}

}  // namespace vkp
