// vkpeople simulate: a deterministic, labelled synthetic dataset (docs/simulator.md).
#include <chrono>
#include <cstdint>
#include <iostream>
#include <optional>


#include "engine/core/error.h"
#include "engine/io/image_file.h"
#include "sim/dataset_writer.h"
#include "sim/preview.h"
#include "sim/scenarios.h"
#include "sim/simulator.h"
#include "host/cli/commands.h"
#include "host/cli/written_outputs.h"

namespace vkp::cli {

namespace {

// Hours of frames at any scenario's rate, and tens of gigabytes: far beyond a useful dataset.
constexpr int kMaxFrames = 100000;

struct SimulateOptions {
  std::string scenario;
  int frames = 100;
  uint64_t seed = 1;
  std::string out;
  bool list = false;
  std::string preview;
};

// Progress on stderr about every 10%, once the run has taken a couple of seconds.
class Progress {
 public:
  void operator()(int done, int total) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int tenth = done * 10 / total;
    if (s < 2.0 || tenth <= last_tenth_) return;
    last_tenth_ = tenth;
    std::cerr << "simulate: " << done << "/" << total << " frames (" << tenth * 10 << "%), "
              << static_cast<int>(done / s * 60.0) << " frames/min\n";
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  int last_tenth_ = 0;
};

void write_preview(const sim::Scenario& s, const std::string& path) {
  const sim::RenderedFrame f = sim::render_frame(s, s.frames - 1);
  const cv::Mat img = sim::preview_image(s, f);
  write_image_atomically(path, img, "--preview: ");
}

int run_simulate(const SimulateOptions& o) {
  if (o.list) {
    for (const auto& line : sim::scenario_descriptions()) std::cout << line << "\n";
    return 0;
  }
  require(!o.scenario.empty(), "--scenario: required (see --list)");
  const sim::Scenario s = sim::make_scenario(o.scenario, o.seed, o.frames);
  require(!o.out.empty() || !o.preview.empty(), "--out: required (the dataset folder to write)");
  WrittenOutputs written;  // a dataset that cannot be written takes the preview back
  if (!o.preview.empty()) {
    write_preview(s, o.preview);
    written.wrote(o.preview);
  }
  if (!o.out.empty()) {
    Progress progress;
    sim::WriteOptions w;
    w.threads = 2;
    w.progress = [&progress](int done, int total) { progress(done, total); };
    sim::write_dataset(s, o.out, w);
  }
  written.done();
  return 0;
}

CommandRunner add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Render a deterministic labelled dataset of people (depth, stereo, thermal)");
  cmd->add_option("--scenario", o->scenario, "scenario name (see --list)");
  cmd->add_option("--frames", o->frames, "number of frames (1 .. 100000, default 100)")
      ->check(CLI::Range(1, kMaxFrames));
  cmd->add_option("--seed", o->seed, "random seed: the same seed gives identical files (default 1)");
  cmd->add_option("--out", o->out, "dataset folder to write (new, empty, or an earlier simulate output)")
      ->check(writable_output_folder());
  cmd->add_flag("--list", o->list, "print the scenarios and exit");
  cmd->add_option("--preview", o->preview, "also write a picture of the last frame with its truth boxes (.png)")
      ->check(writable_png_file());
  return [o] { return run_simulate(*o); };
}

const CommandRegistration kRegistration("simulate", add_simulate_command);

}  // namespace
}  // namespace vkp::cli
