// Seed 003's tracker: people followed by their colour alone. Each detection's hue histogram is
// compared with each track's; every detection picks the track it differs least from, and where
// several pick the same track the one that differs least keeps it while the others give it up
// and choose again, until no two share a track (the seed's own unique assignment, which it
// prefers to the Hungarian algorithm). A detection whose least difference is above a limit
// starts a new track; tracks survive misses for a while. Detections without colour are not
// tracked.
#pragma once
#include <vector>

#include "host/tracking/tracker_types.h"

namespace vkp::tracking {

struct ColourOptions {
  double max_difference = 0.8;  // hue_difference above this: a new person
  double max_unseen_s = 1.0;    // a track dies after this long without a detection
  double memory = 0.7;          // the track's histogram: memory · old + (1 − memory) · new
};

// Detection j's track: index into the tracks, or -1 for a new one. differences(i, j) is track
// i against detection j; pairs above `limit` are never made.
std::vector<int> unique_assignment(const std::vector<std::vector<double>>& differences, size_t detections,
                                   double limit);

class ColourTracker {
 public:
  explicit ColourTracker(ColourOptions options = {}) : options_(options) {}

  // The tracks that took a detection at time t, by id (positions are the detections').
  std::vector<TrackReport> step(double t, const std::vector<Measurement>& measurements);

 private:
  struct Track {
    int id;
    std::vector<float> hue;
    Eigen::Vector2d position;
    double last_seen_s;
  };
  ColourOptions options_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  bool warned_ = false;  // about detections without colour, once
};

}  // namespace vkp::tracking
