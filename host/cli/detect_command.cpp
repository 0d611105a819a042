// vkpeople detect: people in depth frames (RDSF, seed 001, and the other depth methods) or in
// stereo frames (template, seed 000), written as a detections file.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <regex>
#include <sstream>

#include <vkpeople/detector.hpp>

#include <vkpeople/io.hpp>
#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/image_file.h"
#include "engine/core/timing_stats.h"
#include "host/backend_factory.h"
#include "host/cli/commands.h"
#include "host/cli/depth_drawing.h"
#include "host/cli/stereo_source.h"
#include "host/cli/written_outputs.h"
#include "host/model_paths.h"

namespace vkp::cli {

namespace {

struct DetectOptions {
  std::string input;
  std::optional<std::string> camera;
  bool no_verify = false;
  std::string method = "rdsf";
  BackendChoice backend;
  std::string ground = "auto";
  std::string model;
  std::string out = "-";
  int repeat = 1;
  std::string draw;
  std::string windows;
  bool no_occlusion = false;
  double grid_step = 0.1;
  double max_occluded = 1.0;
  int decimation = 1;
  int histogram_step = 0;  // the model's
  // Stereo (--method template):
  std::string left, right;
  std::vector<std::string> background;
  std::string classifier = "both";
  bool full_scan = false;
  int max_disparity = 32;
};

std::optional<FloorPlane> parse_ground(const std::string& text) {
  if (text == "auto") return std::nullopt;
  static const std::regex number(R"(\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*)");
  std::vector<double> v;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    std::smatch m;
    require(std::regex_match(part, m, number), "--ground: expected auto or a,b,c,d, got '" + text + "'");
    const double x = std::strtod(m[1].str().c_str(), nullptr);  // no exception: range checked below
    require(std::isfinite(x), "--ground: " + m[1].str() + " is not a finite number");
    v.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  require(v.size() == 4, "--ground: expected 4 numbers a,b,c,d, got " + std::to_string(v.size()));
  Eigen::Vector4d g(v[0], v[1], v[2], v[3]);
  const double n = g.head<3>().norm();
  require(n > 1e-6 && std::isfinite(n), "--ground: the normal (a, b, c) must not be zero");
  g /= n;
  require(g[3] > 0, "--ground: d must be positive (the camera's height above the floor; DESIGN.md sign)");
  return FloorPlane{g};
}

std::string numbered(const std::string& path, int frame, bool many) {
  if (!many) return path;
  const std::filesystem::path p(path);
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_%06d", frame);
  return (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
}

// Every scanned window with its score, one CSV row each: for looking at what the classifier saw.
void write_windows(const std::string& path, const std::vector<ScoredWindow>& windows) {
  std::ostringstream csv;
  csv << "floor_x,floor_y,floor_z,vote_x,vote_y,vote_z,u,v,w,h,score,evaluated,rejected\n";
  for (const ScoredWindow& w : windows) {
    csv << w.floor_point.x() << ',' << w.floor_point.y() << ',' << w.floor_point.z() << ',' << w.vote.x() << ','
        << w.vote.y() << ',' << w.vote.z() << ',' << w.box.u << ',' << w.box.v << ',' << w.box.w << ',' << w.box.h
        << ',' << static_cast<float>(w.score) << ',' << w.evaluated << ',' << (w.rejected ? 1 : 0) << '\n';
  }
  const std::string text = csv.str();
  write_file_atomically(path, text);
}

DetectorParams detector_params(const DetectOptions& o, std::shared_ptr<Backend> backend) {
  DetectorParams p;
  p.backend = std::move(backend);
  // stereo-thermal's model is the thermal one (its filter bank and fusion thresholds); stereo-segments has none.
  const std::string model = o.method == "stereo-thermal" ? "thermal" : o.method;
  p.model_path = o.model.empty() ? default_model_path(model + ".json") : o.model;
  p.stereo_segments.verify = !o.no_verify;
  p.floor = parse_ground(o.ground);
  p.keep_windows = !o.windows.empty();
  p.rdsf.occlusion = !o.no_occlusion;
  p.rdsf.grid_step_m = o.grid_step;
  p.rdsf.max_occluded = o.max_occluded;
  p.rdsf.decimation = o.decimation;
  p.rdsf.histogram_step = o.histogram_step;
  p.template_asc.full_scan = o.full_scan;
  p.template_asc.classifier = o.classifier == "template" ? TemplateClassifier::TemplateOnly
                              : o.classifier == "asc"    ? TemplateClassifier::AscOnly
                                                         : TemplateClassifier::Both;
  p.template_asc.max_disparity = o.max_disparity;
  return p;
}

// One frame: the detector o.repeat times (each timed into ms), the frame's windows and picture
// when asked (draw(path, d) writes it), and its line on stderr.
template <class Draw>
Detections detect_frame(PeopleDetector& detector, const SensorFrame& frame, const DetectOptions& o, int number,
                        bool many, const std::string& shown_path, std::vector<double>& ms, WrittenOutputs& written,
                        Draw draw) {
  Detections d;
  for (int k = 0; k < o.repeat; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    d = detector.detect(frame);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  if (!o.windows.empty()) {
    const std::string path = numbered(o.windows, number, many);
    write_windows(path, d.windows);
    written.wrote(path);
  }
  if (!o.draw.empty()) {
    const std::string path = numbered(o.draw, number, many);
    draw(path, d);
    written.wrote(path);
  }
  double kernel_ms = 0;
  for (const auto& k : d.kernel_times) kernel_ms += k.ms;
  std::cerr << "vkpeople: " << shown_path << ": " << d.windows_scanned << " windows, " << d.people.size()
            << " people, kernels " << kernel_ms << " ms";
  if (o.repeat > 1)
    for (const auto& k : d.kernel_times) std::cerr << (&k == &d.kernel_times.front() ? " (" : ", ") << k.kernel << " " << k.ms;
  std::cerr << (o.repeat > 1 && !d.kernel_times.empty() ? ")\n" : "\n");
  return d;
}

StereoSource stereo_source(const DetectOptions& o) {
  if (!o.input.empty()) {
    require(o.left.empty() && o.right.empty(), "--input: give a dataset or --left/--right, not both");
    std::error_code ec;
    require(std::filesystem::is_directory(o.input, ec) && is_dataset_dir(o.input),
            "--input: " + o.input + ": --method " + o.method + " reads a stereo dataset folder made by simulate");
    return StereoSource::dataset(o.input, o.camera, o.method == "template");
  }
  require(o.method == "template", "--input: --method " + o.method + " reads a stereo dataset folder made by simulate");
  require(!o.left.empty() && !o.right.empty(), "--left and --right: --method template needs both views (or --input)");
  require(o.background.size() == 2, "--background: the person-free left and right views are needed with --left/--right");
  require(o.camera.has_value(), "--camera: the stereo rig's camera file is needed with --left/--right");
  return StereoSource::files(o.left, o.right, o.background[0], o.background[1], *o.camera);
}

// The stereo detector's run: frames from a dataset or a pair of files.
int run_detect_stereo(const DetectOptions& o) {
  parse_ground(o.ground);
  const StereoSource source = stereo_source(o);
  std::shared_ptr<Backend> backend = make_backend(o.backend);
  DetectorParams params = detector_params(o, backend);
  if (o.method == "template") params.template_asc.background = source.background();
  params.keep_windows = params.keep_windows || !o.draw.empty();
  auto detector = PeopleDetector::create(o.method, params);

  DetectionsFile out;
  out.backend = detector->backend().description;
  out.camera = source.camera().depth.intrinsics();
  WrittenOutputs written;
  std::vector<double> ms;
  for (size_t i = 0; i < source.size(); ++i) {
    const SensorFrame frame = source.load_frame(i);
    const Detections d = detect_frame(*detector, frame, o, source.frame_number(i), source.size() > 1, source.path(i), ms,
                                      written, [&](const std::string& path, const Detections& found) {
                                        draw_stereo_detections(path, frame.stereo->left, found);
                                      });
    if (!out.ground_plane && d.floor_origin != FloorOrigin::Missing) out.ground_plane = d.floor;
    out.frames.push_back({source.frame_number(i), source.name(i), d.people, source.time_s(i), std::nullopt});
  }
  out.timing_ms = timing_stats(ms);
  write_detections_or_stdout(o.out, out);
  written.done();
  return 0;
}

int run_detect(const DetectOptions& o) {
  if (o.method == "template" || o.method == "stereo-segments" || o.method == "stereo-thermal")
    return run_detect_stereo(o);
  require(!o.input.empty(), "--input: required for --method " + o.method);
  require(o.left.empty() && o.right.empty() && o.background.empty(),
          "--left/--right/--background: only with --method template (stereo)");
  parse_ground(o.ground);  // the options first: a bad one is said before any file is read
  const FrameSource source(o.input, o.camera);
  std::shared_ptr<Backend> backend = make_backend(o.backend);
  auto detector = PeopleDetector::create(o.method, detector_params(o, backend));

  DetectionsFile out;
  out.backend = detector->backend().description;
  WrittenOutputs written;  // a frame that fails takes back the pictures and windows of those before it
  std::vector<double> ms;
  for (size_t i = 0; i < source.size(); ++i) {
    const SensorFrame frame = source.load_frame(i);
    const DepthFrame& depth = *frame.depth;
    const Detections d = detect_frame(*detector, frame, o, source.frame_number(i), source.size() > 1, source.path(i), ms,
                                      written, [&](const std::string& path, const Detections& found) {
                                        draw_detections(path, depth, found.people);
                                      });
    if (i == 0) out.camera = *depth.camera;
    if (!out.ground_plane && d.floor_origin != FloorOrigin::Missing) out.ground_plane = d.floor;
    out.frames.push_back({source.frame_number(i), source.name(i), d.people, source.time_s(i), source.camera_to_world(i)});
  }
  out.timing_ms = timing_stats(ms);
  write_detections_or_stdout(o.out, out);
  written.done();
  return 0;
}

CommandRunner add_detect_command(CLI::App& app) {
  auto o = std::make_shared<DetectOptions>();
  CLI::App* cmd = app.add_subcommand("detect", "people in depth frames, as a detections file");
  cmd->add_option("--input", o->input,
                  "a .pcd, a depth .png (with --camera), a folder, a pattern, or a simulate dataset (for --method "
                  "template: a stereo dataset with its person-free views)");
  cmd->add_option("--camera", o->camera, "camera file (OpenCV YAML/JSON)");
  cmd->add_option("--method", o->method,
                  "detector: rdsf (default for depth input), planview, slices, template (stereo), stereo-segments "
                  "(stereo) or stereo-thermal (stereo + thermal)");
  add_backend_options(cmd, o->backend);
  cmd->add_option("--ground", o->ground, "auto, or the floor plane a,b,c,d (normal up, d = camera height)");
  cmd->add_option("--model", o->model, "model file (default: models/METHOD.json)");
  cmd->add_option("--out", o->out, "detections file (default: stdout)")->check(writable_output_file());
  cmd->add_option("--repeat", o->repeat, "detect N times per frame and report the timing")->check(CLI::Range(1, 100000));
  cmd->add_option("--draw", o->draw, "write the depth image with boxes and distances (FILE.png; numbered per frame)")
      ->check(writable_output_image());
  cmd->add_option("--windows", o->windows, "write every scanned window and its score (FILE.csv; numbered per frame)")
      ->check(writable_output_file());
  cmd->add_option("--grid-step", o->grid_step, "raster-scan step on the floor, metres")->check(CLI::Range(0.02, 0.5));
  cmd->add_option("--max-occluded", o->max_occluded,
                  "drop a detection when more than this fraction of its upper body's readings are hidden by "
                  "something nearer (default 1: keep all)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--no-occlusion", o->no_occlusion, "score without occlusion weighting (seed 001 eq. 6)");
  cmd->add_option("--decimate", o->decimation,
                  "histograms and windows at 1/N of the frame's resolution (every N-th pixel; boxes in the "
                  "frame's pixels)")
      ->check(CLI::Range(1, 4));
  cmd->add_option("--histogram-step", o->histogram_step,
                  "integral histogram on every N-th pixel edge (window cells rounded to it; all pixels count; "
                  "default: the step the model was trained at)")
      ->check(CLI::Range(1, 8));
  cmd->add_option("--left", o->left, "template: the left view (with --right, --background, --camera)");
  cmd->add_option("--right", o->right, "template: the right view");
  cmd->add_option("--background", o->background, "template: the person-free left and right views")->expected(2);
  cmd->add_option("--classifier", o->classifier, "template: both (the cascade), template or asc alone")
      ->check(CLI::IsMember({"both", "template", "asc"}))
      ->capture_default_str();
  cmd->add_flag("--no-verify", o->no_verify,
                "stereo-segments, stereo-thermal: every segment, without the head-shoulder verification");
  cmd->add_flag("--full-scan", o->full_scan, "template: the full multi-scale scan instead of the foreground's windows");
  cmd->add_option("--max-disparity", o->max_disparity, "template: block matching's disparity candidates, pixels")
      ->check(CLI::Range(4, 256))
      ->capture_default_str();
  return [o] { return run_detect(*o); };
}

const CommandRegistration kRegistration("detect", add_detect_command);

}  // namespace
}  // namespace vkp::cli
