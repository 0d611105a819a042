// Reproducible depth frames for tests, benchmarks and the demo when no real frame is at hand:
// a tilted floor, a back wall and a few box-shaped "bodies", with sensor holes and
// out-of-range values sprinkled in, so every quantisation branch is exercised.
#pragma once
#include <cstdint>

#include <vkpeople/frames.hpp>

namespace vkp {

DepthFrame synthetic_depth_frame(int width, int height, uint64_t seed);

}  // namespace vkp
