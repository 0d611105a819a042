// Pictures of what was found: the depth image colour-mapped (near = warm, no reading = black)
// with each detection's box, labelled with its distance and, for a track, its id.
#pragma once
#include <string>
#include <vector>

#include <vkpeople/detections.hpp>
#include <vkpeople/frames.hpp>

namespace vkp::cli {

// Writes the PNG atomically. Detections without a box (w or h 0) are left out.
void draw_detections(const std::string& path, const DepthFrame& frame, const std::vector<Detection>& detections);

}  // namespace vkp::cli
