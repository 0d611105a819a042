// The host scheduler: several streams of sensor frames through their detectors on one device,
// fused and tracked over time.
//
//   per stream:  loader thread ──queue──▶ lane thread ──queue──▶ ┐
//                (reads, decodes)          (detectors)            ├─▶ caller's thread: frames put
//   per stream:  loader thread ──queue──▶ lane thread ──queue──▶ ┘   in time order, fused per
//                                                                     time step, tracked
// A lane submits frame i to its detectors (PeopleDetector::submit) and then finishes frame i−1
// on the host while the device works on i. Queues hold in_flight frames each, with
// back-pressure; a live stream drops its oldest frame instead of waiting. Each stream's frames
// run through its detectors in order and the tracker sees the steps in time order, so the
// tracks are the same for any in_flight, thread timing or backend that gives the same detections.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <vkpeople/backend.hpp>
#include <vkpeople/detections.hpp>
#include <vkpeople/detector.hpp>

#include "host/tracking/people_tracker.h"

namespace vkp::scheduler {

struct StreamSpec {
  std::string input;                  // what FrameSource reads: a dataset, a file, a folder, a frame list
  std::optional<std::string> camera;  // a camera file for every frame of it
  bool live = false;                  // drop the oldest waiting frame rather than wait
};

struct Progress {
  size_t steps = 0, frames = 0, frames_total = 0;
  double fps = 0;
  size_t tracks_alive = 0;
};

struct SchedulerOptions {
  std::vector<std::string> methods = {"rdsf"};  // registered detector names, run on every stream
  int in_flight = 2;                            // frames per queue; 1: no overlap of host and device work
  // Each stream's backend (streams run side by side on one device, each with its own queue of
  // submissions); default: create_backend(BackendKind::Auto).
  std::function<std::shared_ptr<Backend>()> make_backend;
  DetectorParams detector;  // its backend is ignored: make_backend gives each stream its own
  tracking::TrackingOptions tracking;
  // > 0: the detectors also report people scored down to this fraction of their threshold, and
  // the tracker takes those weak detections only to keep tracks alive (ByteTrack's second
  // pass): its high_score becomes the first detector's threshold, its low_score that fraction of it.
  double weak_fraction = 0;
  double same_step_s = 1e-3;     // frames of different streams this close in time are one time step
  double reorder_window_s = 0.2;  // a stream's frames are put in time order within this window
  std::function<void(const Progress&)> on_progress;
  // After each time step: the tracked frame and the depth frame of its first stream (null if none).
  std::function<void(const FrameDetections&, const DepthFrame*)> on_step;
  // > 0: every this many time steps (and after the last), the process's resident memory and open
  // files and the streams' backends' usage go in the telemetry's "resources", so that a long run
  // can be checked for growth (scripts/soak).
  size_t resources_every = 0;
  // false: RunResult::tracks keeps no frames (on_step still sees every one), so that a run of
  // hours holds nothing per frame.
  bool keep_frames = true;
};

struct RunResult {
  // One frame per time step. One stream: its frames, in its camera frame. Several: the world
  // frame (every stream needs camera_to_world), ground_plane z = 0, fused detections with their
  // sources.
  DetectionsFile tracks;
  nlohmann::json telemetry;  // stage_telemetry.h, plus "late_frames", "dropped_frames", "in_flight", "streams"
};

// Runs every stream to its end. Throws Error naming the stream's input or frame on bad input.
RunResult run_streams(const std::vector<StreamSpec>& streams, const SchedulerOptions& options);

}  // namespace vkp::scheduler
