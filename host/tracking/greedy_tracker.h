// The plain baseline a tracker must beat: each detection goes to the nearest free track within
// a fixed distance (nearest pairs first), every detection left over starts a track at once, and
// a track dies after a time unseen. No motion model, no gate but distance, no birth logic.
#pragma once
#include <vector>

#include "host/tracking/tracker_types.h"

namespace vkp::tracking {

struct GreedyOptions {
  double max_distance_m = 0.5;
  double max_unseen_s = 1.0;
};

class GreedyTracker {
 public:
  explicit GreedyTracker(GreedyOptions options = {}) : options_(options) {}

  // The tracks that took a detection at time t, by id.
  std::vector<TrackReport> step(double t, const std::vector<Measurement>& measurements);

 private:
  struct Track {
    int id;
    Eigen::Vector2d position, velocity;
    double last_seen_s;
  };
  GreedyOptions options_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
};

}  // namespace vkp::tracking
