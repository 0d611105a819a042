// Pictures of what was found: the depth image colour-mapped (near = warm, no reading = black)
// with each detection's box, labelled with its distance and, for a track, its id.
#pragma once
#include <string>
#include <vector>

#include <vkpeople/detections.hpp>
#include <vkpeople/detector.hpp>
#include <vkpeople/frames.hpp>

namespace vkp::cli {

// Writes the PNG atomically. Detections without a box (w or h 0) are left out.
void draw_detections(const std::string& path, const DepthFrame& frame, const std::vector<Detection>& detections);

// The left view of a stereo frame with its foreground tinted blue (where given), the windows the
// classifier accepted in thin yellow and the detections in green with their distance.
void draw_stereo_detections(const std::string& path, const GrayImage& left, const Detections& d);

}  // namespace vkp::cli
