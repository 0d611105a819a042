// vkpeople train template: seed 000's pose templates, asc codebook and cascade thresholds from
// simulated stereo datasets (docs/methods/template_asc.md).
#pragma once
#include <CLI/CLI.hpp>

#include "host/cli/commands.h"

namespace vkp::cli {

// Adds the subcommand to `train` and returns what runs it.
CommandRunner add_train_template(CLI::App& train);

}  // namespace vkp::cli
