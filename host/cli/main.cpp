// vkpeople: finds people in depth, stereo and thermal images (see README.md and DESIGN.md).
#include <exception>
#include <iostream>
#include <map>
#include <new>

#include "engine/core/error.h"
#include "host/cli/commands.h"

namespace {

// A command made of subcommands (`train rdsf`) given none, or one it does not have: CLI11 would
// say only "A subcommand is required", naming neither.
std::string subcommand_problem(CLI::App& app, int argc, char** argv) {
  if (argc < 2) return "";
  const auto named = [](const char* name) { return [name](CLI::App* a) { return a->get_name() == name; }; };
  const auto found = app.get_subcommands(named(argv[1]));
  if (found.empty()) return "";
  std::string valid;
  for (CLI::App* sub : found.front()->get_subcommands([](CLI::App*) { return true; }))
    valid += (valid.empty() ? "" : ", ") + sub->get_name();
  if (valid.empty() || (argc > 2 && argv[2][0] == '-')) return "";
  const std::string command = argv[1];
  if (argc == 2) return command + ": give one of " + valid + " (see vkpeople " + command + " --help)";
  if (found.front()->get_subcommands(named(argv[2])).empty())
    return command + ": unknown subcommand '" + argv[2] + "' (valid: " + valid + ")";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vkpeople: people detection in depth, stereo and thermal images on Vulkan or the CPU"};
  app.require_subcommand(1);
  std::map<std::string, vkp::cli::CommandRunner> runners;
  for (const auto& c : vkp::cli::registered_commands()) runners[c.name] = c.factory(app);
  vkp::cli::check_numbers(app);

  if (argc > 1 && argv[1][0] != '-' && runners.count(argv[1]) == 0) {
    std::cerr << "vkpeople: unknown command '" << argv[1] << "' (see vkpeople --help)\n";
    return 2;
  }
  if (const std::string why = subcommand_problem(app, argc, argv); !why.empty()) {
    std::cerr << "vkpeople: " << why << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "vkpeople: " << e.what() << " (see vkpeople --help)\n";
    return 2;
  }
  vkp::cli::log_to_stderr();
  try {
    for (auto& [name, run] : runners)
      if (app.got_subcommand(name)) return run();
    return 2;
  } catch (const vkp::Error& e) {
    std::cerr << "vkpeople: " << vkp::cli::in_flag_terms(e.what()) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "vkpeople: out of memory: the input or the options ask for more than this machine has\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "vkpeople: internal error: " << e.what() << "\n";
    return 1;
  }
}
