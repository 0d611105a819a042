// The vkpeople subcommands register themselves: each host/cli/<name>_command.cpp defines
//   const vkp::cli::CommandRegistration kRegistration("name", add_name_command);
// where add_name_command puts the subcommand and its options on the CLI11 app and returns the
// function that runs it once options are parsed (returning the exit status).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "host/backend_factory.h"

namespace vkp::cli {

using CommandRunner = std::function<int()>;
using CommandFactory = std::function<CommandRunner(CLI::App&)>;

struct CommandRegistration {
  CommandRegistration(std::string name, CommandFactory factory);
};

struct RegisteredCommand {
  std::string name;
  CommandFactory factory;
};
// Sorted by name, so --help lists them in a stable order.
std::vector<RegisteredCommand> registered_commands();

// --backend auto|cpu|vulkan and --device N, as every command that runs kernels takes them.
void add_backend_options(CLI::App* cmd, BackendChoice& choice);

}  // namespace vkp::cli
