// vkpeople: finds people in depth, stereo and thermal images (see README.md and DESIGN.md).
#include <exception>
#include <iostream>
#include <map>

#include "engine/core/error.h"
#include "host/cli/commands.h"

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
  } catch (const std::exception& e) {
    std::cerr << "vkpeople: internal error: " << e.what() << "\n";
    return 1;
  }
}
