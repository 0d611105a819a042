// One simulated frame: the scene at the frame's time, rendered into each sensor the scenario
// has, with the frame's truth. Frames are independent of each other (motion.h, random.h), so a
// run may render them in any order on any thread and get the same bytes.
#pragma once
#include <vector>

#include <opencv2/core.hpp>

#include <vkpeople/frames.hpp>
#include <vkpeople/io.hpp>
#include "sim/renderer.h"
#include "sim/scenarios.h"

namespace vkp::sim {

struct RenderedFrame {
  int index = 0;
  Scene scene;          // the frame's whole scene
  GBuffer view;         // the depth (or stereo left) camera's G-buffer
  FrameDetections truth;  // with time_s, and camera_to_world when the camera moves
  DepthFrame depth;     // metres: the sensor's reading, or for stereo the left view's true depth
  cv::Mat color;        // Kinect: 8-bit BGR registered to depth
  cv::Mat amplitude;    // ToF: 16-bit return amplitude
  cv::Mat left, right;  // stereo: 8-bit grey
  cv::Mat disparity;    // stereo: 16-bit round(16·d), true disparity of the left view
  cv::Mat thermal;      // thermal: 16-bit kelvin x 100 in the thermal camera's own view
  cv::Mat labels;       // 16-bit person id + 1 per pixel of the depth/left view
  cv::Mat thermal_labels;  // thermal: the same for the thermal camera's view
  cv::Mat right_labels; // stereo: the same for the right view (not written; for evaluations)
};

// Static scene plus the people present at the frame's time (frame_time).
Scene scene_at(const Scenario& s, int frame);

RenderedFrame render_frame(const Scenario& s, int frame);

// The frame's file names, as written into DIR ("000012_depth.png", ...), in a fixed order.
std::vector<std::pair<std::string, std::string>> frame_files(const Scenario& s, int frame);  // (kind, name)

}  // namespace vkp::sim
