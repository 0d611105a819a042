#include "host/tracking/colour_tracker.h"

#include <algorithm>
#include <set>

#include "engine/core/log.h"
#include "host/tracking/hue_histogram.h"

namespace vkp::tracking {

namespace {

// Detection j's best track among those it has not given up, or -1.
int best_track(const std::vector<std::vector<double>>& d, size_t j, const std::set<int>& given_up, double limit) {
  int best = -1;
  for (size_t i = 0; i < d.size(); ++i)
    if (!given_up.count(static_cast<int>(i)) && d[i][j] <= limit && (best < 0 || d[i][j] < d[best][j]))
      best = static_cast<int>(i);
  return best;
}

}  // namespace

std::vector<int> unique_assignment(const std::vector<std::vector<double>>& d, size_t detections, double limit) {
  std::vector<int> choice(detections, -1);
  std::vector<std::set<int>> given_up(detections);
  for (bool clash = true; clash;) {
    for (size_t j = 0; j < detections; ++j) choice[j] = best_track(d, j, given_up[j], limit);
    clash = false;
    for (size_t i = 0; i < d.size(); ++i) {
      int keeper = -1;
      for (size_t j = 0; j < detections; ++j)
        if (choice[j] == static_cast<int>(i) && (keeper < 0 || d[i][j] < d[i][keeper])) keeper = static_cast<int>(j);
      for (size_t j = 0; j < detections; ++j)
        if (choice[j] == static_cast<int>(i) && static_cast<int>(j) != keeper) {
          given_up[j].insert(static_cast<int>(i));
          clash = true;
        }
    }
  }
  return choice;
}

std::vector<TrackReport> ColourTracker::step(double t, const std::vector<Measurement>& z) {
  std::erase_if(tracks_, [&](const Track& tr) { return t - tr.last_seen_s > options_.max_unseen_s; });
  std::vector<size_t> coloured;
  for (size_t j = 0; j < z.size(); ++j)
    if (!z[j].hue.empty()) coloured.push_back(j);
  if (!z.empty() && coloured.empty() && !warned_) {
    log_message(LogLevel::Warning, "the colour tracker got detections without colour (the frames have no registered "
                                   "RGB, or the regions too few coloured pixels); they are not tracked");
    warned_ = true;
  }
  std::vector<std::vector<double>> d(tracks_.size(), std::vector<double>(coloured.size()));
  for (size_t i = 0; i < tracks_.size(); ++i)
    for (size_t k = 0; k < coloured.size(); ++k) d[i][k] = hue_difference(tracks_[i].hue, z[coloured[k]].hue);
  const std::vector<int> choice = unique_assignment(d, coloured.size(), options_.max_difference);
  std::vector<TrackReport> out;
  for (size_t k = 0; k < coloured.size(); ++k) {
    const Measurement& m = z[coloured[k]];
    if (choice[k] < 0) {
      tracks_.push_back({next_id_++, m.hue, m.position, t});
      out.push_back({tracks_.back().id, m.position, Eigen::Vector2d::Zero(), m.index, false});
      continue;
    }
    Track& tr = tracks_[choice[k]];
    follow_hue(tr.hue, m.hue, options_.memory);
    const Eigen::Vector2d v = t > tr.last_seen_s ? Eigen::Vector2d((m.position - tr.position) / (t - tr.last_seen_s))
                                                 : Eigen::Vector2d::Zero();
    tr.position = m.position;
    tr.last_seen_s = t;
    out.push_back({tr.id, m.position, v, m.index, false});
  }
  std::sort(out.begin(), out.end(), [](const TrackReport& a, const TrackReport& b) { return a.id < b.id; });
  return out;
}

}  // namespace vkp::tracking
