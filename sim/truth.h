// The truth of one frame, as seen by the depth (or stereo left) camera:
//   center  the centre of the body's 3D extent (its world bounding box), in the camera frame
//   height  the person's standing height
//   box     the image box of the whole body's projection, visible and occluded parts alike,
//           clipped to the image (u, v, w, h in pixels, covering whole pixels)
//   visible pixels where the body is the nearest surface and the sensor has a reading (measured
//           depth > 0) / pixels the body would cover alone
// People whose body covers no pixel are left out; a person inside the view but hidden, or one the
// sensor does not read (beyond its range, too dark), has visible 0 and stays.
#pragma once
#include <string>

#include <opencv2/core.hpp>

#include <vkpeople/io.hpp>
#include "sim/renderer.h"
#include "sim/scene.h"

namespace vkp::sim {

// `measured` is the sensor's depth of the view (m, 0 = no reading), one value per G-buffer pixel.
FrameDetections frame_truth(const Scene& scene, const GBuffer& g, const std::vector<float>& measured,
                            const View& view, int frame, const std::string& source);

// 16-bit: person id + 1 where a body is the nearest surface, 0 elsewhere.
cv::Mat person_labels(const Scene& scene, const GBuffer& g);

// One truth in the world frame (z up, floor z = 0) for the people that several fixed cameras of
// one scene see: per frame every person some camera's truth holds, its center in world
// coordinates, visible the largest over the cameras, and the center, pose word and height of the
// camera that sees it most (the first on a tie); box [0, 0, 0, 0], as there is no one image.
// per_camera[k] holds camera k's truth frames (the same frames in the same order), whose pose is
// camera_to_world[k]. No camera; ground_plane (0, 0, 1, 0).
DetectionsFile world_truth(const std::vector<std::vector<FrameDetections>>& per_camera,
                           const std::vector<Pose>& camera_to_world);

}  // namespace vkp::sim
