#include "host/cli/tracking_options.h"

#include "host/cli/commands.h"

namespace vkp::cli {

tracking::TrackingOptions TrackingFlags::options() const {
  tracking::TrackingOptions o = defaults;
  o.kind = tracker == "greedy"   ? tracking::TrackerKind::Greedy
           : tracker == "colour" ? tracking::TrackerKind::Colour
                                 : tracking::TrackerKind::Kalman;
  o.fps = fps;
  return o;
}

void add_tracking_options(CLI::App* cmd, TrackingFlags& f) {
  tracking::TrackerOptions& k = f.defaults.kalman;
  cmd->add_option("--tracker", f.tracker,
                  "kalman (default), greedy (the nearest-neighbour baseline) or colour (seed 003: hue alone)")
      ->check(CLI::IsMember({"kalman", "greedy", "colour"}));
  cmd->add_option("--appearance-weight", k.appearance_weight,
                  "kalman: weight of the hue difference in the pairing cost, where frames have colour (default 2)")
      ->check(non_negative_number());
  cmd->add_option("--fps", f.fps, "frame rate, for frames that carry no time_s")->check(positive_number());
  cmd->add_option("--high-score", k.high_score, "detections scored at least this may start tracks (default 0)");
  cmd->add_option("--low-score", k.low_score, "detections from this up to --high-score only keep tracks alive");
  cmd->add_option("--birth-hits", k.birth_hits, "detections that confirm a track (default 3) ...")
      ->check(positive_number());
  cmd->add_option("--birth-window", k.birth_window_s, "... within this many seconds (default 1)")
      ->check(non_negative_number());
  cmd->add_option("--max-unseen", k.max_unseen_s, "seconds a track in plain view lives unseen (default 1)")
      ->check(non_negative_number());
  cmd->add_option("--max-occluded", k.max_occluded_s, "seconds a hidden track lives unseen (default 3)")
      ->check(non_negative_number());
  cmd->add_option("--coast", k.coast_report_s, "seconds an unseen track is still reported, predicted (default 0.3)")
      ->check(non_negative_number());
  cmd->add_option("--accel-sigma", k.accel_sigma, "white-noise acceleration of the motion model, m/s^2 (default 2)")
      ->check(positive_number());
  cmd->add_option("--noise-base", f.defaults.noise.base_m,
                  "a detection's floor position error across the line of sight, metres (default 0.08)")
      ->check(positive_number());
  cmd->add_option("--noise-range2", f.defaults.noise.per_range2,
                  "its growth along the line of sight with the squared range, m per m^2 (default 0.004)")
      ->check(non_negative_number());
  cmd->add_option("--gate", k.gate, "squared Mahalanobis gate for pairing (default 13.8)")->check(positive_number());
}

}  // namespace vkp::cli
