// From a frame's detections (camera frame) to the tracker's measurements on the floor, and from
// the tracks back to detections. The tracking frame is the world frame when the frame carries the
// camera's pose (camera_to_world: world z up, floor z = 0), else the floor frame under the camera
// (engine/geometry/projection.h); x, y of that frame are the floor coordinates the tracker uses.
#pragma once
#include <optional>
#include <vector>

#include <vkpeople/detections.hpp>
#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "host/tracking/tracker_types.h"

namespace vkp::tracking {

// Where one camera sits in the tracking frame at one frame.
struct TrackFrame {
  Pose camera_to_track;  // p_track = camera_to_track.apply(p_camera)
};

// The world frame from camera_to_world where given, else the floor frame of `ground`; Error
// naming `where` when there is neither.
TrackFrame track_frame_of(const std::optional<Pose>& camera_to_world, const std::optional<FloorPlane>& ground,
                          const std::string& where);

// How far off a detection's floor position may be: sigma_along = base + per_range2 · r² along
// the line of sight (depth noise grows with the square of the range r, metres) and base across it.
struct MeasurementNoise {
  double base_m = 0.08;
  double per_range2 = 0.004;  // m per m²: a Kinect's depth noise at 4 m adds about 6 cm
  Eigen::Matrix2d covariance(const Eigen::Vector2d& floor_point, const Eigen::Vector2d& camera_foot) const;
};

// One measurement per detection at or above min_score, Measurement::index = its index in dets;
// with `image` (the detections' frame, with registered colour) each carries its hue histogram.
std::vector<Measurement> measurements_of(const std::vector<Detection>& dets, const TrackFrame& frame,
                                         const MeasurementNoise& noise, double min_score,
                                         const DepthFrame* image = nullptr);

// The detections with the tracks' ids and velocities (camera frame), and one predicted
// detection (method "track", score 0) for each track reported without a detection.
// Detections no track took keep track_id null.
std::vector<Detection> detections_with_tracks(const std::vector<Detection>& dets, const std::vector<TrackReport>& tracks,
                                              const TrackFrame& frame);

}  // namespace vkp::tracking
