// vkpeople train thermal: the thermal filter bank and blob rules (engine/thermal/) from simulated
// datasets with a thermal camera, or from box annotations of real infrared images.
#pragma once
#include <CLI/CLI.hpp>

#include "host/cli/commands.h"

namespace vkp::cli {

// Adds the subcommand to `train` and returns what runs it.
CommandRunner add_train_thermal(CLI::App& train);

}  // namespace vkp::cli
