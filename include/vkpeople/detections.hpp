// People found in a frame, and the detections file of DESIGN.md that holds them (also the truth
// file `vkpeople simulate` writes: truth adds id, visible and pose per person).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vkpeople/geometry.hpp>

namespace vkp {

// Device time of one kernel of a submitted frame, milliseconds (0 where the device has no timer).
struct KernelTime {
  std::string kernel;
  double ms = 0;
};

// Medians and percentiles of repeated timings, milliseconds.
struct TimingStats {
  double median = 0;
  double p90 = 0;
  int runs = 0;
};

// A detection that a fused detection was made of: which stream and method saw it, where, how
// strongly.
struct DetectionSource {
  int stream = 0;
  std::string method;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // in its own stream's camera frame
  double score = 0;
};

struct Detection {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // body centre, camera frame, metres
  double height = 0;                                 // body height, metres
  ImageBox box;                                      // image box, pixels
  double score = 0;                                  // the method's confidence (RDSF: the mode's mass)
  std::string method;                                // the detector's registered name ("rdsf")
  std::optional<int> track_id;
  // Tracks only: the track's velocity, m/s, in the frame of `center`.
  std::optional<Eigen::Vector3d> velocity;
  // Fused detections only: the detections of the streams and methods it was fused from.
  std::vector<DetectionSource> sources;
  // Truth only:
  std::optional<int> id;
  std::optional<double> visible;  // fraction of the body visible, 0..1
  // The angle along the floor between where the person faces and the way to the camera,
  // 0..180 degrees: 0 facing the camera, 90 side on, 180 its back to it.
  std::optional<double> facing_deg;
  // Truth: "front", "walking", ... ("" when not known); the planview detector: "frontal" or
  // "profile", the shape class it saw.
  std::string pose;
};

struct FrameDetections {
  int frame = 0;
  std::string source;
  std::vector<Detection> detections;
  std::optional<double> time_s;  // the frame's timestamp, seconds
  // Where the camera was at this frame (p_world = rotation * p_camera + translation), for a
  // camera that moves (the simulator writes it); detections stay in the camera frame.
  std::optional<Pose> camera_to_world;
};

// DESIGN.md's detections file; its members are named as the file's keys.
struct DetectionsFile {
  std::optional<Intrinsics> camera;
  std::optional<FloorPlane> ground_plane;  // the floor plane the detections stand on
  std::string backend;
  std::optional<TimingStats> timing_ms;
  std::vector<FrameDetections> frames;
};

}  // namespace vkp
