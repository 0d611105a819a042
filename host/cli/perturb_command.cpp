// vkpeople perturb: detections made from a truth file with a detector's kinds of error (misses,
// jitter, false detections), to measure a tracker alone (eval/perturbed_truth.h).
#include <memory>

#include <vkpeople/io.hpp>

#include "eval/perturbed_truth.h"
#include "host/cli/commands.h"

namespace vkp::cli {

namespace {

struct PerturbCommandOptions {
  std::string truth, out = "-";
  PerturbOptions perturb;
};

CommandRunner add_perturb_command(CLI::App& app) {
  auto o = std::make_shared<PerturbCommandOptions>();
  CLI::App* cmd = app.add_subcommand("perturb", "detections made from a truth file with misses, jitter and false ones");
  cmd->add_option("--truth", o->truth, "truth file (as simulate writes it)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "detections file (default: stdout)")->check(writable_output_file());
  cmd->add_option("--drop", o->perturb.drop, "probability that a visible person is missed (default 0.2)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--false-per-frame", o->perturb.false_per_frame, "mean false detections per frame (default 0.3)")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--jitter", o->perturb.jitter_m, "floor position noise, metres per axis (default 0.08)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--seed", o->perturb.seed, "random seed (default 1)");
  return [o] {
    write_detections_or_stdout(o->out, perturb_truth(read_detections(o->truth), o->perturb, o->truth));
    return 0;
  };
}

const CommandRegistration kRegistration("perturb", add_perturb_command);

}  // namespace

}  // namespace vkp::cli
