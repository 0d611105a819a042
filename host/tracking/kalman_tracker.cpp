#include "host/tracking/kalman_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/LU>

#include "engine/core/assignment.h"
#include "engine/core/error.h"
#include "host/tracking/hue_histogram.h"

namespace vkp::tracking {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<int> where(size_t n, const std::function<bool(int)>& keep) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(n); ++i)
    if (keep(i)) out.push_back(i);
  return out;
}

// Written so that NaN fails too.
void require_positive(double v, const char* field) {
  require(v > 0 && std::isfinite(v), std::string("TrackerOptions::") + field + ": must be a positive number, is " +
                                         std::to_string(v));
}

void require_non_negative(double v, const char* field) {
  require(v >= 0 && std::isfinite(v), std::string("TrackerOptions::") + field +
                                          ": must be a number that is not negative, is " + std::to_string(v));
}

}  // namespace

KalmanTracker::KalmanTracker(TrackerOptions options) : options_(options) {
  require_positive(options_.accel_sigma, "accel_sigma");
  require_positive(options_.initial_velocity_sigma, "initial_velocity_sigma");
  require_positive(options_.gate, "gate");
  require_positive(options_.bearing_gate, "bearing_gate");
  require(options_.birth_hits >= 1, "TrackerOptions::birth_hits: must be at least 1");
  require(std::isfinite(options_.high_score), "TrackerOptions::high_score: must be a finite number");
  require(std::isfinite(options_.low_score), "TrackerOptions::low_score: must be a finite number");
  require(options_.low_score <= options_.high_score, "TrackerOptions::low_score: must not exceed high_score");
  require_non_negative(options_.max_unseen_s, "max_unseen_s");
  require_non_negative(options_.max_occluded_s, "max_occluded_s");
  require_non_negative(options_.coast_report_s, "coast_report_s");
  require_non_negative(options_.appearance_weight, "appearance_weight");
  require(options_.colour_memory >= 0 && options_.colour_memory <= 1, "TrackerOptions::colour_memory: must be in 0..1");
  require_non_negative(options_.birth_window_s, "birth_window_s");
  require(options_.birth_hits == 1 || options_.birth_window_s > 0,
          "TrackerOptions::birth_window_s: must be positive when a track needs more than one hit");
}

void KalmanTracker::reset() {
  tracks_.clear();
  next_id_ = 1;
  last_t_.reset();
}

size_t KalmanTracker::alive() const {
  size_t n = 0;
  for (const Track& t : tracks_) n += t.id.has_value();
  return n;
}

void KalmanTracker::predict(double t) {
  for (Track& tr : tracks_) {
    tr.filter.predict(t - tr.predicted_s, options_.accel_sigma);
    tr.predicted_s = t;
    tr.bearing = -1;
  }
}

// Pairs `tracks` with `dets` (indices into tracks_ and z) at the least total negative
// log-likelihood, -log N(z; Hx, S) up to a constant, among the pairs inside the gate.
void KalmanTracker::associate(std::vector<int> tracks, const std::vector<Measurement>& z, std::vector<int> dets,
                              std::vector<int>& track_of_det, std::vector<bool>& matched_track) const {
  if (tracks.empty() || dets.empty()) return;
  Eigen::MatrixXd cost(tracks.size(), dets.size());
  for (size_t i = 0; i < tracks.size(); ++i)
    for (size_t j = 0; j < dets.size(); ++j) {
      const KalmanCv& f = tracks_[tracks[i]].filter;
      const Measurement& m = z[dets[j]];
      const double d2 = f.mahalanobis2(m.position, m.covariance);
      cost(i, j) = d2 > options_.gate ? kInf : d2 + std::log(f.innovation_cov(m.covariance).determinant());
      const std::vector<float>& hue = tracks_[tracks[i]].hue;
      if (cost(i, j) != kInf && options_.appearance_weight > 0 && !hue.empty() && !m.hue.empty())
        cost(i, j) += options_.appearance_weight * hue_difference(hue, m.hue);
    }
  for (const auto& [i, j] : max_matching_min_cost(cost)) {
    track_of_det[dets[j]] = tracks[i];
    matched_track[tracks[i]] = true;
  }
}

std::vector<TrackReport> KalmanTracker::step(double t, const std::vector<Measurement>& z,
                                             const OcclusionTest& occluded,
                                             const std::vector<BearingMeasurement>& bearings) {
  require(!last_t_ || t >= *last_t_, "KalmanTracker::step: time " + std::to_string(t) +
                                         " s is before the previous step's " + std::to_string(last_t_.value_or(0)) +
                                         " s (order the frames first)");
  last_t_ = t;
  predict(t);
  std::vector<int> track_of_det(z.size(), -1);
  std::vector<bool> matched(tracks_.size(), false);
  const auto high = [&](int j) { return z[j].score >= options_.high_score && track_of_det[j] < 0; };
  const auto low = [&](int j) {
    return z[j].score >= options_.low_score && z[j].score < options_.high_score && track_of_det[j] < 0;
  };
  const auto confirmed = [&](int i) { return tracks_[i].id.has_value() && !matched[i]; };
  associate(where(tracks_.size(), confirmed), z, where(z.size(), high), track_of_det, matched);
  associate(where(tracks_.size(), confirmed), z, where(z.size(), low), track_of_det, matched);
  associate(where(tracks_.size(), [&](int i) { return !tracks_[i].id && !matched[i]; }), z, where(z.size(), high),
            track_of_det, matched);
  take_bearings(t, bearings, matched);
  const std::vector<int> det_of_track = update_and_age(t, z, track_of_det, matched, occluded);
  return reports(t, z, det_of_track);
}

// The confirmed tracks that took no detection, paired with the bearings inside the gate at the
// least total squared Mahalanobis distance; each pair is an extended Kalman update.
void KalmanTracker::take_bearings(double t, const std::vector<BearingMeasurement>& bearings,
                                  std::vector<bool>& matched) {
  const std::vector<int> free = where(tracks_.size(), [&](int i) { return tracks_[i].id.has_value() && !matched[i]; });
  if (free.empty() || bearings.empty()) return;
  Eigen::MatrixXd cost(free.size(), bearings.size());
  for (size_t i = 0; i < free.size(); ++i)
    for (size_t j = 0; j < bearings.size(); ++j) {
      const BearingMeasurement& b = bearings[j];
      const double d2 = tracks_[free[i]].filter.bearing_mahalanobis2(b.sensor, b.bearing_rad, b.sigma_rad);
      cost(i, j) = d2 > options_.bearing_gate ? kInf : d2;
    }
  for (const auto& [i, j] : max_matching_min_cost(cost)) {
    Track& tr = tracks_[free[i]];
    tr.filter.update_bearing(bearings[j].sensor, bearings[j].bearing_rad, bearings[j].sigma_rad);
    tr.last_seen_s = t;
    tr.occluded = false;
    tr.bearing = bearings[j].index;
    matched[free[i]] = true;
  }
}

std::vector<int> KalmanTracker::update_and_age(double t, const std::vector<Measurement>& z,
                                               const std::vector<int>& track_of_det, const std::vector<bool>& matched,
                                               const OcclusionTest& occluded) {
  std::vector<int> det_of_old(tracks_.size(), -1);
  for (size_t j = 0; j < z.size(); ++j) {
    if (track_of_det[j] < 0) continue;
    det_of_old[track_of_det[j]] = static_cast<int>(j);
    Track& tr = tracks_[track_of_det[j]];
    tr.filter.update(z[j].position, z[j].covariance);
    tr.hits += 1;
    tr.last_seen_s = t;
    tr.occluded = false;
    follow_hue(tr.hue, z[j].hue, options_.colour_memory);
  }
  std::vector<Track> kept;
  std::vector<int> det_of_track, free_dets;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    Track& tr = tracks_[i];
    if (!matched[i] && tr.id) tr.occluded = occluded && occluded(tr.filter.position());
    // A hidden person's track lives at least as long as one in plain view.
    const double life = tr.occluded ? std::max(options_.max_occluded_s, options_.max_unseen_s) : options_.max_unseen_s;
    const bool dead = tr.id ? t - tr.last_seen_s > life : t - tr.first_s > options_.birth_window_s;
    if (dead) {
      // A tentative track too slow to be confirmed gives its detection back: it may start anew.
      if (det_of_old[i] >= 0) free_dets.push_back(det_of_old[i]);
      continue;
    }
    kept.push_back(std::move(tr));
    det_of_track.push_back(det_of_old[i]);
  }
  tracks_ = std::move(kept);
  for (size_t j = 0; j < z.size(); ++j) {
    const bool free =
        track_of_det[j] < 0 || std::find(free_dets.begin(), free_dets.end(), static_cast<int>(j)) != free_dets.end();
    if (free && z[j].score >= options_.high_score) {
      tracks_.push_back({KalmanCv(z[j].position, z[j].covariance, options_.initial_velocity_sigma), std::nullopt, t, t,
                         t, 1, false, z[j].hue});
      det_of_track.push_back(static_cast<int>(j));
    }
  }
  for (Track& tr : tracks_)
    if (!tr.id && tr.hits >= options_.birth_hits) tr.id = next_id_++;
  return det_of_track;
}

std::vector<TrackReport> KalmanTracker::reports(double t, const std::vector<Measurement>& z,
                                                const std::vector<int>& det_of_track) const {
  std::vector<TrackReport> out;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    const Track& tr = tracks_[i];
    if (!tr.id || t - tr.last_seen_s > options_.coast_report_s) continue;
    const int det = det_of_track[i];
    out.push_back({*tr.id, tr.filter.position(), tr.filter.velocity(), det >= 0 ? z[det].index : -1,
                   tr.occluded, tr.bearing});
  }
  std::sort(out.begin(), out.end(), [](const TrackReport& a, const TrackReport& b) { return a.id < b.id; });
  return out;
}

}  // namespace vkp::tracking
