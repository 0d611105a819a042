// vkpeople train slices: seed 003's fit-error threshold set on simulated datasets
// (docs/methods/slices.md).
#pragma once
#include <CLI/CLI.hpp>

#include "host/cli/commands.h"

namespace vkp::cli {

// Adds the subcommand to `train` and returns what runs it.
CommandRunner add_train_slices(CLI::App& train);

}  // namespace vkp::cli
