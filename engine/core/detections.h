// The detections file of DESIGN.md, which is also the truth file `simulate` writes (truth adds
// id, visible and pose per person). Read by `eval`, written by `detect` and `simulate`.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/geometry/camera.h"
#include "engine/floor/floor_plane.h"
#include "engine/geometry/intrinsics.h"
#include "engine/core/timing_stats.h"

namespace vkp {

struct Detection {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // body centre, camera frame, metres
  double height = 0;                                 // body height, metres
  ImageBox box;                                      // image box, pixels
  double score = 0;
  std::string method;
  std::optional<int> track_id;
  // Truth only:
  std::optional<int> id;
  std::optional<double> visible;  // fraction of the body visible, 0..1
  std::string pose;               // "front", "walking", ... ("" when not known)
};

struct FrameDetections {
  int frame = 0;
  std::string source;
  std::vector<Detection> detections;
};

struct DetectionsFile {
  std::optional<Intrinsics> camera;
  std::optional<FloorPlane> ground_plane;
  std::string backend;
  std::optional<TimingStats> timing_ms;
  std::vector<FrameDetections> frames;
};

// Throws Error naming the file and the offending key (with its frame index) on anything that
// does not fit the format.
DetectionsFile read_detections(const std::string& path);
DetectionsFile parse_detections(const std::string& json_text, const std::string& name_for_errors);
// Writes atomically; "-" writes to stdout.
void write_detections(const std::string& path, const DetectionsFile& file);
std::string detections_to_json(const DetectionsFile& file, int indent = -1);

}  // namespace vkp
