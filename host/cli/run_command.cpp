// vkpeople run: the scheduler. Streams of frames through detectors, fused and tracked
// (host/scheduler/scheduler.h), written as the detections file with track ids, with the run's
// telemetry under "telemetry".
#include <filesystem>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include <vkpeople/io.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "host/cli/commands.h"
#include "host/cli/depth_drawing.h"
#include "host/cli/tracking_options.h"
#include "host/cli/written_outputs.h"
#include "host/model_paths.h"
#include "host/scheduler/scheduler.h"
#include "host/tracking/mot_csv.h"

namespace vkp::cli {

namespace {

struct RunOptions {
  std::vector<std::string> inputs;
  std::optional<std::string> camera;
  std::string methods = "rdsf";
  BackendChoice backend;
  int in_flight = 2;
  double weak_fraction = 0;
  bool live = false;
  bool no_frames = false;
  size_t resources_every = 0;
  std::string out = "-", mot, model, draw_dir;
  TrackingFlags tracking;
};

std::vector<std::string> split_methods(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
    out.push_back(text.substr(start, comma - start));
  out.push_back(text.substr(start));  // "rdsf," ends in an empty name, which getline would drop
  for (const std::string& m : out) require(!m.empty(), "--method: an empty name in '" + text + "'");
  return out;
}

// The first backend settles what --backend auto means (and says so once); the rest follow it.
std::function<std::shared_ptr<Backend>()> backend_maker(const BackendChoice& choice) {
  auto first = std::shared_ptr<Backend>(make_backend(choice));
  BackendChoice settled = choice;
  settled.name = first->device().name == "cpu" ? "cpu" : "vulkan";
  return [first, settled]() mutable -> std::shared_ptr<Backend> {
    if (first) return std::exchange(first, nullptr);
    return make_backend(settled);
  };
}

// One line, rewritten in place, while stderr is a terminal.
std::function<void(const scheduler::Progress&)> progress_bar() {
  if (!isatty(STDERR_FILENO)) return {};
  return [](const scheduler::Progress& p) {
    std::fprintf(stderr, "\rvkpeople run: %zu/%zu frames, %.1f steps/s, %zu tracks alive   ", p.frames, p.frames_total,
                 p.fps, p.tracks_alive);
  };
}

// Each frame's depth with its tracks, drawn into dir as frame_NNNNNN.png. The folder is made with
// the first picture, so that a run that fails before it leaves none; a folder it made is taken
// back whole, one that was there keeps what it held before.
std::function<void(const FrameDetections&, const DepthFrame*)> draw_into(const std::string& dir,
                                                                        WrittenOutputs& written) {
  std::error_code ec;
  const bool existed = std::filesystem::exists(dir, ec);
  return [dir, existed, &written, made = false](const FrameDetections& f, const DepthFrame* depth) mutable {
    if (!depth) return;
    if (!made) {
      std::error_code error;
      std::filesystem::create_directories(dir, error);
      require_io(!error, "--draw-dir: cannot make " + dir + ": " + error.message());
      if (!existed) written.wrote(dir);
      made = true;
    }
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", f.frame);
    const std::string path = (std::filesystem::path(dir) / name).string();
    draw_detections(path, *depth, f.detections);
    if (existed) written.wrote(path);
  };
}

int run_run(const RunOptions& o) {
  scheduler::SchedulerOptions s;
  s.methods = split_methods(o.methods);
  s.in_flight = o.in_flight;
  s.weak_fraction = o.weak_fraction;
  s.make_backend = backend_maker(o.backend);
  if (!o.model.empty()) {
    require(s.methods.size() == 1, "--model: names one model file; give one --method with it");
    s.detector.model_path = o.model;
  } else {
    s.detector.models_dir = std::filesystem::path(default_model_path("rdsf.json")).parent_path();  // where every method's is
  }
  s.tracking = o.tracking.options();
  s.on_progress = progress_bar();
  s.keep_frames = !o.no_frames;
  s.resources_every = o.resources_every;
  require(!o.no_frames || o.mot.empty(), "--mot: there are no frames to write with --no-frames");
  WrittenOutputs written;  // a run that fails takes back its pictures and the MOT file
  if (!o.draw_dir.empty()) {
    require(o.inputs.size() == 1, "--draw-dir: draws one stream's frames; give one --input");
    s.on_step = draw_into(o.draw_dir, written);
  }
  std::vector<scheduler::StreamSpec> streams;
  for (const std::string& in : o.inputs) streams.push_back({in, o.camera, o.live});
  const scheduler::RunResult r = scheduler::run_streams(streams, s);
  if (s.on_progress) std::fprintf(stderr, "\n");
  if (!o.mot.empty()) {
    tracking::write_mot_csv(o.mot, r.tracks);
    written.wrote(o.mot);
  }
  nlohmann::json j = nlohmann::json::parse(detections_to_json(r.tracks));
  j["telemetry"] = r.telemetry;
  const std::string text = j.dump(1) + "\n";
  if (o.out == "-") {
    std::cout << text;
  } else {
    write_file_atomically(o.out, text);
  }
  written.done();
  return 0;
}

CommandRunner add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "streams through detectors, fusion and tracking (the scheduler)");
  cmd->add_option("--input", o->inputs, "a stream: dataset, file, folder, pattern or frame list (repeat for more)")
      ->required();
  cmd->add_option("--camera", o->camera, "camera file for every frame of every stream");
  cmd->add_option("--method", o->methods, "detectors, comma-separated (default rdsf)");
  add_backend_options(cmd, o->backend);
  cmd->add_option("--model", o->model, "model file of the one --method (default: models/METHOD.json)");
  cmd->add_option("--in-flight", o->in_flight, "frames per pipeline queue; 1 = no overlap (default 2)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--weak", o->weak_fraction,
                  "also detect down to this fraction of the detector's threshold; weak detections only keep tracks "
                  "alive (default 0: none)")
      ->check(CLI::Range(0.0, 0.99));
  cmd->add_flag("--live", o->live,
                "read the inputs as live sources: when the detectors fall behind, the oldest waiting frame is "
                "dropped (counted in telemetry.dropped_frames); without it no frame is ever dropped");
  cmd->add_option("--out", o->out, "tracks: the detections file with track_id, velocity and telemetry (default: stdout)")
      ->check(writable_output_file());
  cmd->add_option("--mot", o->mot, "also write the tracks as a MOTChallenge CSV")->check(writable_output_file());
  cmd->add_option("--draw-dir", o->draw_dir, "write each frame's depth with the tracks' boxes and ids (one stream)")
      ->check(writable_output_folder());
  cmd->add_flag("--no-frames", o->no_frames,
                "keep no tracked frames: the output holds the header and telemetry only (runs of hours)");
  cmd->add_option("--resources-every", o->resources_every,
                  "every N steps, sample resident memory, open files and the backends' objects into "
                  "telemetry.resources")
      ->check(CLI::Range(size_t{1}, size_t{1} << 40));
  add_tracking_options(cmd, o->tracking);
  return [o] { return run_run(*o); };
}

const CommandRegistration kRegistration("run", add_run_command);

}  // namespace

}  // namespace vkp::cli
