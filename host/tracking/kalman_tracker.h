// The tracker of people on the floor: a constant-velocity Kalman filter per person, detections
// paired with tracks by the Hungarian algorithm under a Mahalanobis gate, in three passes as
// ByteTrack does (confirmed tracks with confident detections; the confirmed tracks left with
// the weak detections, which keep a track alive but never start one; tentative tracks with the
// confident detections left). Births and deaths count seconds, not frames, and a track whose
// person is hidden behind nearer readings lives longer than one that is in plain view and unseen.
#pragma once
#include <optional>
#include <vector>

#include "host/tracking/kalman_cv.h"
#include "host/tracking/tracker_types.h"

namespace vkp::tracking {

struct TrackerOptions {
  double accel_sigma = 2.0;             // m/s²: how hard people change their walk
  double initial_velocity_sigma = 1.5;  // m/s: a new track's unknown velocity
  double gate = 13.8;                   // squared Mahalanobis distance: χ² of 2 dof at 99.9%
  double high_score = 0;                // detections scored at least this may start tracks
  double low_score = 0;                 // detections in [low_score, high_score) only keep tracks alive
  int birth_hits = 3;                   // a track is confirmed after this many detections ...
  double birth_window_s = 1.0;          // ... within this time of its first one
  double max_unseen_s = 1.0;            // a confirmed track in plain view dies after this time unseen
  double max_occluded_s = 3.0;          // ... and one whose person is hidden, after this (or max_unseen_s if longer)
  double coast_report_s = 0.3;          // unseen tracks are still reported (predicted) for this long
  // Where detections carry hue histograms: the pairing cost adds appearance_weight times the
  // hue difference (0..2, hue_histogram.h) between the detection and the track's colour, which
  // follows its detections as colour_memory · old + (1 − colour_memory) · new.
  double appearance_weight = 2;
  double colour_memory = 0.7;
  double bearing_gate = 10.8;  // squared Mahalanobis distance of a bearing: χ² of 1 dof at 99.9%
};

class KalmanTracker {
 public:
  explicit KalmanTracker(TrackerOptions options = {});

  // One time step at t seconds (not before the previous step's: Error otherwise). Returns the
  // confirmed tracks that took a detection or a bearing, or were last seen within
  // coast_report_s, by id. Bearings go to the confirmed tracks that took no detection.
  std::vector<TrackReport> step(double t, const std::vector<Measurement>& measurements,
                                const OcclusionTest& occluded = {}, const std::vector<BearingMeasurement>& bearings = {});

  size_t alive() const;  // confirmed tracks now
  void reset();

 private:
  struct Track {
    KalmanCv filter;
    std::optional<int> id;  // set when confirmed
    double first_s = 0, last_seen_s = 0, predicted_s = 0;
    int hits = 1;
    bool occluded = false;
    std::vector<float> hue;
    int bearing = -1;  // the bearing taken this step
  };

  void predict(double t);
  void take_bearings(double t, const std::vector<BearingMeasurement>& bearings, std::vector<bool>& matched);
  void associate(std::vector<int> tracks, const std::vector<Measurement>& z, std::vector<int> dets,
                 std::vector<int>& track_of_det, std::vector<bool>& matched_track) const;
  // Updates the matched tracks, drops the dead, starts tentative tracks and confirms them;
  // returns the detection each track (as now numbered) took, -1 for none.
  std::vector<int> update_and_age(double t, const std::vector<Measurement>& z, const std::vector<int>& track_of_det,
                                  const std::vector<bool>& matched, const OcclusionTest& occluded);
  std::vector<TrackReport> reports(double t, const std::vector<Measurement>& z,
                                   const std::vector<int>& det_of_track) const;

  TrackerOptions options_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  std::optional<double> last_t_;
};

}  // namespace vkp::tracking
