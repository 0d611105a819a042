// The tracker that `vkpeople track` and `vkpeople run` drive: detections in, the same detections
// with track ids out, through the Kalman tracker or the greedy baseline; and tracking a whole
// detections file in time order.
#pragma once
#include <optional>
#include <vector>

#include <vkpeople/detections.hpp>

#include "host/tracking/colour_tracker.h"
#include "host/tracking/greedy_tracker.h"
#include "host/tracking/kalman_tracker.h"
#include "host/tracking/track_frame.h"

namespace vkp::tracking {

enum class TrackerKind {
  Kalman,  // kalman_tracker.h
  Greedy,  // the nearest-neighbour baseline, greedy_tracker.h
  Colour,  // seed 003's colour-only tracker, colour_tracker.h
};

struct TrackingOptions {
  TrackerKind kind = TrackerKind::Kalman;
  TrackerOptions kalman;
  GreedyOptions greedy_options;
  ColourOptions colour_options;
  MeasurementNoise noise;
  double fusion_gate = 9.21;  // squared Mahalanobis distance under which detections of two sources fuse (χ²₂, 99 %)
  std::optional<double> fps;  // the time of frames without time_s: frame number / fps
};

class PeopleTracker {
 public:
  explicit PeopleTracker(const TrackingOptions& options);

  // One time step in the tracking frame.
  std::vector<TrackReport> step(double t, const std::vector<Measurement>& measurements,
                                const OcclusionTest& occluded = {});
  // One frame of one camera: its detections with track ids (track_frame.h).
  std::vector<Detection> step(double t, const std::vector<Detection>& detections, const TrackFrame& frame,
                              const OcclusionTest& occluded = {}, const DepthFrame* image = nullptr);
  size_t alive() const;
  double min_score() const;  // detections below this are not measured at all

 private:
  TrackingOptions options_;
  KalmanTracker kalman_;
  GreedyTracker greedy_;
  ColourTracker colour_;
  size_t reported_ = 0;  // tracks reported at the last step (the baselines' count of live tracks)
};

// The frame's time: time_s, else frame / fps; Error naming `where` when it has neither.
double frame_time(const FrameDetections& frame, const std::optional<double>& fps, const std::string& where);

// The file's frames in time order (ties keep the file's order), tracked: each frame's detections
// with track ids and velocities, and predicted detections for tracks that missed a detection.
// Error naming `name` and the frame for a frame without a time or without a floor.
DetectionsFile track_detections(const DetectionsFile& file, const TrackingOptions& options, const std::string& name);

}  // namespace vkp::tracking
