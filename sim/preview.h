// A picture of one simulated frame for docs and eyeballing: the depth colour-mapped, the colour
// or left image and the thermal image side by side, each with the truth boxes and ids.
#pragma once
#include <opencv2/core.hpp>

#include "sim/scenarios.h"
#include "sim/simulator.h"

namespace vkp::sim {

cv::Mat preview_image(const Scenario& s, const RenderedFrame& f);

}  // namespace vkp::sim
