// The person-free stereo views of a scenario: its static scene (furniture, walls, no people)
// rendered and shaded like any frame, with their own noise draws. What a background-subtraction
// model is given as "L0, R0" (METHODS.md A.1), written by `simulate` as background_left.png and
// background_right.png for the stereo scenarios.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/scenarios.h"

namespace vkp::sim {

struct BackgroundViews {
  cv::Mat left, right;  // 8-bit grey, the size of the stereo views
};

// Deterministic for the scenario's seed (noise from the kLeftNoise / kRightNoise streams at the
// whole-run index, which no frame uses). Throws Error for a scenario without stereo.
BackgroundViews render_background_views(const Scenario& s);

// The dataset files: (kind, name) as written into DIR; empty for a scenario without stereo.
std::vector<std::pair<std::string, std::string>> background_files(const Scenario& s);

}  // namespace vkp::sim
