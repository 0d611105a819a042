#include "host/cli/commands.h"

#include <algorithm>

namespace vkp::cli {

namespace {
std::vector<RegisteredCommand>& registry() {
  static std::vector<RegisteredCommand> r;  // function-local: safe across static initialisers
  return r;
}
}  // namespace

CommandRegistration::CommandRegistration(std::string name, CommandFactory factory) {
  registry().push_back({std::move(name), std::move(factory)});
}

std::vector<RegisteredCommand> registered_commands() {
  auto r = registry();
  std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return r;
}

void add_backend_options(CLI::App* cmd, BackendChoice& choice) {
  cmd->add_option("--backend", choice.name, "auto | cpu | vulkan")->check(CLI::IsMember({"auto", "cpu", "vulkan"}));
  cmd->add_option("--device", choice.device, "Vulkan device index (see vkpeople info)")->check(CLI::NonNegativeNumber);
}

}  // namespace vkp::cli
