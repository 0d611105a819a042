// The vkpeople subcommands: each registers its options on the CLI11 app and runs when chosen.
#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace vkp::cli {

// Each returns the function that runs the subcommand once options are parsed (exit status).
std::function<int()> add_info_command(CLI::App& app);
std::function<int()> add_histogram_command(CLI::App& app);

}  // namespace vkp::cli
