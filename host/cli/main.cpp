// vkpeople: finds people in depth, stereo and thermal images (see README.md and DESIGN.md).
#include <exception>
#include <iostream>

#include "engine/error.h"
#include "host/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"vkpeople: people detection in depth, stereo and thermal images on Vulkan or the CPU"};
  app.require_subcommand(1);
  auto info = vkp::cli::add_info_command(app);
  auto histogram = vkp::cli::add_histogram_command(app);
  const auto known = [&](const char* name) {
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      if (sub->get_name() == name) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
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
  try {
    if (app.got_subcommand("info")) return info();
    if (app.got_subcommand("histogram")) return histogram();
    return 2;
  } catch (const vkp::Error& e) {
    std::cerr << "vkpeople: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "vkpeople: internal error: " << e.what() << "\n";
    return 1;
  }
}
