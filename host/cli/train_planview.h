// vkpeople train planview: seed 004's segmentation and SVM trained on simulated datasets
// (docs/methods/planview.md).
#pragma once
#include <CLI/CLI.hpp>

#include "host/cli/commands.h"

namespace vkp::cli {

// Adds the subcommand to `train` and returns what runs it.
CommandRunner add_train_planview(CLI::App& train);

}  // namespace vkp::cli
