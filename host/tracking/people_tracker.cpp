#include "host/tracking/people_tracker.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "engine/core/error.h"

namespace vkp::tracking {

namespace {

const TrackingOptions& checked(const TrackingOptions& o) {
  require(o.noise.base_m > 0 && std::isfinite(o.noise.base_m),
          "MeasurementNoise::base_m: must be a positive number of metres, is " + std::to_string(o.noise.base_m));
  require(o.noise.per_range2 >= 0 && std::isfinite(o.noise.per_range2),
          "MeasurementNoise::per_range2: must be a number that is not negative, is " +
              std::to_string(o.noise.per_range2));
  require(!o.fps || (*o.fps > 0 && std::isfinite(*o.fps)),
          "TrackingOptions::fps: must be a positive number, is " + std::to_string(o.fps.value_or(0)));
  return o;
}

}  // namespace

PeopleTracker::PeopleTracker(const TrackingOptions& options)
    : options_(checked(options)), kalman_(options.kalman), greedy_(options.greedy_options), colour_(options.colour_options) {}

std::vector<TrackReport> PeopleTracker::step(double t, const std::vector<Measurement>& z,
                                             const OcclusionTest& occluded) {
  if (options_.kind == TrackerKind::Kalman) return kalman_.step(t, z, occluded);
  auto reports = options_.kind == TrackerKind::Greedy ? greedy_.step(t, z) : colour_.step(t, z);
  reported_ = reports.size();
  return reports;
}

std::vector<Detection> PeopleTracker::step(double t, const std::vector<Detection>& detections, const TrackFrame& frame,
                                           const OcclusionTest& occluded, const DepthFrame* image) {
  const auto z = measurements_of(detections, frame, options_.noise, min_score(), image);
  return detections_with_tracks(detections, step(t, z, occluded), frame);
}

size_t PeopleTracker::alive() const { return options_.kind == TrackerKind::Kalman ? kalman_.alive() : reported_; }

double PeopleTracker::min_score() const {
  return options_.kind == TrackerKind::Kalman ? options_.kalman.low_score : options_.kalman.high_score;
}

double frame_time(const FrameDetections& frame, const std::optional<double>& fps, const std::string& where) {
  if (frame.time_s) return *frame.time_s;
  require(fps && *fps > 0, where + ": frame " + std::to_string(frame.frame) +
                               " has no time_s; give the frame rate (TrackingOptions::fps) to time it");
  return frame.frame / *fps;
}

DetectionsFile track_detections(const DetectionsFile& file, const TrackingOptions& options, const std::string& name) {
  std::vector<double> times(file.frames.size());
  for (size_t i = 0; i < file.frames.size(); ++i) times[i] = frame_time(file.frames[i], options.fps, name);
  std::vector<size_t> order(file.frames.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return times[a] < times[b]; });
  DetectionsFile out = file;
  out.frames.clear();
  PeopleTracker tracker(options);
  for (size_t i : order) {
    FrameDetections f = file.frames[i];
    const std::string where = name + ": frame " + std::to_string(f.frame);
    f.detections = tracker.step(times[i], f.detections, track_frame_of(f.camera_to_world, file.ground_plane, where));
    if (!f.time_s) f.time_s = times[i];
    out.frames.push_back(std::move(f));
  }
  return out;
}

}  // namespace vkp::tracking
