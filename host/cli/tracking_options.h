// The tracker's flags, shared by `vkpeople track` and `vkpeople run`.
#pragma once
#include <optional>

#include <CLI/CLI.hpp>

#include "host/tracking/people_tracker.h"

namespace vkp::cli {

struct TrackingFlags {
  std::string tracker = "kalman";  // kalman | greedy
  std::optional<double> fps;
  tracking::TrackingOptions defaults;
  tracking::TrackingOptions options() const;
};

void add_tracking_options(CLI::App* cmd, TrackingFlags& flags);

}  // namespace vkp::cli
