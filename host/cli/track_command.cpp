// vkpeople track: tracks the people of a detections file that some program wrote, on the floor
// plane, in time order (host/tracking/people_tracker.h).
#include <memory>
#include <optional>
#include <string>

#include <vkpeople/io.hpp>

#include "host/cli/commands.h"
#include "host/cli/tracking_options.h"
#include "host/cli/written_outputs.h"
#include "host/tracking/mot_csv.h"
#include "host/tracking/people_tracker.h"

namespace vkp::cli {

namespace {

struct TrackCommandOptions {
  std::string detections, out = "-", mot;
  TrackingFlags tracking;
};

int run_track(const TrackCommandOptions& o) {
  const DetectionsFile in = read_detections(o.detections);
  const DetectionsFile out = tracking::track_detections(in, o.tracking.options(), o.detections);
  WrittenOutputs written;
  if (!o.mot.empty()) {
    tracking::write_mot_csv(o.mot, out);
    written.wrote(o.mot);
  }
  write_detections_or_stdout(o.out, out);
  written.done();
  return 0;
}

CommandRunner add_track_command(CLI::App& app) {
  auto o = std::make_shared<TrackCommandOptions>();
  CLI::App* cmd = app.add_subcommand("track", "tracks the people of a detections file over time");
  cmd->add_option("--detections", o->detections, "detections file (DESIGN.md format)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "tracks: the detections file with track_id and velocity (default: stdout)")
      ->check(writable_output_file());
  cmd->add_option("--mot", o->mot, "also write the tracks as a MOTChallenge CSV")->check(writable_output_file());
  add_tracking_options(cmd, o->tracking);
  return [o] { return run_track(*o); };
}

const CommandRegistration kRegistration("track", add_track_command);

}  // namespace

}  // namespace vkp::cli
