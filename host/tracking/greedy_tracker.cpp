#include "host/tracking/greedy_tracker.h"

#include <algorithm>
#include <tuple>

namespace vkp::tracking {

std::vector<TrackReport> GreedyTracker::step(double t, const std::vector<Measurement>& z) {
  std::vector<std::tuple<double, int, int>> pairs;  // distance, track, detection
  for (size_t i = 0; i < tracks_.size(); ++i)
    for (size_t j = 0; j < z.size(); ++j) {
      const double d = (tracks_[i].position - z[j].position).norm();
      if (d <= options_.max_distance_m) pairs.emplace_back(d, static_cast<int>(i), static_cast<int>(j));
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> det_of_track(tracks_.size(), -1), track_of_det(z.size(), -1);
  for (const auto& [d, i, j] : pairs)
    if (det_of_track[i] < 0 && track_of_det[j] < 0) {
      det_of_track[i] = j;
      track_of_det[j] = i;
    }
  std::vector<TrackReport> out;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    if (det_of_track[i] < 0) continue;
    Track& tr = tracks_[i];
    const Measurement& m = z[det_of_track[i]];
    if (t > tr.last_seen_s) tr.velocity = (m.position - tr.position) / (t - tr.last_seen_s);
    tr.position = m.position;
    tr.last_seen_s = t;
    out.push_back({tr.id, tr.position, tr.velocity, m.index, false});
  }
  std::erase_if(tracks_, [&](const Track& tr) { return t - tr.last_seen_s > options_.max_unseen_s; });
  for (size_t j = 0; j < z.size(); ++j)
    if (track_of_det[j] < 0) {
      tracks_.push_back({next_id_++, z[j].position, Eigen::Vector2d::Zero(), t});
      out.push_back({tracks_.back().id, z[j].position, Eigen::Vector2d::Zero(), z[j].index, false});
    }
  std::sort(out.begin(), out.end(), [](const TrackReport& a, const TrackReport& b) { return a.id < b.id; });
  return out;
}

}  // namespace vkp::tracking
