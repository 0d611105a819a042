// vkpeople thermal: people in infrared images alone (engine/thermal/; docs/methods/stereo_thermal.md).
// One JSON object per image: {"source", "width", "height", "detections": [{"box", "score"}]};
// with --truth, the images it annotates are scored (IoU >= 0.3) and the score is printed instead.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <vkpeople/io.hpp>
#include <vkpeople/thermal.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/image_file.h"
#include "engine/thermal/thermal_detector.h"
#include "eval/thermal_boxes.h"
#include "host/backend_factory.h"
#include "host/cli/commands.h"
#include "host/cli/thermal_folds.h"
#include "host/cli/written_outputs.h"

namespace vkp::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Options {
  std::string input, model, out, draw, truth, hold_out;
  double kelvin_per_unit = 0;
  bool json = false;
  BackendChoice backend;
};

bool is_image(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff" || ext == ".pgm";
}

std::vector<fs::path> images_of(const std::string& input) {
  std::error_code ec;
  if (!fs::is_directory(input, ec)) {
    require_io(fs::is_regular_file(input, ec), "--input: " + input + ": no such file or folder");
    return {input};
  }
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(input, ec))
    if (e.is_regular_file() && is_image(e.path())) out.push_back(e.path());
  require_io(!ec, "--input: " + input + ": cannot list the folder");
  require_io(!out.empty(), "--input: " + input + ": no .png/.jpg/.tif images in the folder");
  std::sort(out.begin(), out.end());
  // The outputs are named after the image without its extension: two images may not share it.
  for (size_t i = 1; i < out.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      require_io(out[i].stem() != out[j].stem(), "--input: " + input + ": " + out[j].filename().string() + " and " +
                                                     out[i].filename().string() + " would write the same outputs");
  return out;
}

json image_json(const fs::path& source, const ThermalImage& image, const ThermalDetections& d) {
  json dets = json::array();
  for (const ThermalPerson& p : d.people)
    dets.push_back({{"box", {p.box.u, p.box.v, p.box.w, p.box.h}}, {"score", p.score}});
  return {{"source", source.filename().string()},
          {"width", image.shape.width},
          {"height", image.shape.height},
          {"detections", dets}};
}

std::vector<ImageBox> boxes_of(const ThermalDetections& d) {
  std::vector<ImageBox> out;
  for (const ThermalPerson& p : d.people) out.push_back(p.box);
  return out;
}

// The image through automatic_gain, people in green, truth in blue.
void draw(const std::string& path, const ThermalImage& image, const ThermalDetections& d, const ThermalTruthImage* truth) {
  const ThermalImage stretched = thermal::automatic_gain(image);
  cv::Mat grey(image.shape.height, image.shape.width, CV_8UC1);
  for (size_t i = 0; i < stretched.values.size(); ++i) grey.data[i] = static_cast<uint8_t>(stretched.values[i]);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  const int thick = std::max(1, image.shape.width / 400);
  const auto rect = [&](const ImageBox& b, const cv::Scalar& c) {
    cv::rectangle(bgr, cv::Rect(int(b.u), int(b.v), int(b.w), int(b.h)), c, thick);
  };
  if (truth != nullptr)
    for (const ImageBox& b : truth->match) rect(b, {255, 128, 0});
  for (const ThermalPerson& p : d.people) rect(p.box, {0, 220, 0});
  write_image_atomically(path, bgr, "--draw");
}

// The annotated image of `truth` with source's file name, if any.
const ThermalTruthImage* annotation_of(const std::vector<ThermalTruthImage>& truth, const fs::path& source) {
  for (const ThermalTruthImage& t : truth)
    if (fs::path(t.file).filename() == source.filename()) return &t;
  return nullptr;
}

void print_score(const BoxScore& s, int images, bool as_json) {
  if (as_json) {
    std::cout << json{{"images", images},          {"min_iou", 0.3},
                      {"true_positives", s.true_positives}, {"false_positives", s.false_positives},
                      {"misses", s.misses},         {"precision", s.precision()},
                      {"recall", s.recall()}}
                     .dump()
              << "\n";
    return;
  }
  std::cout << images << " annotated images: precision " << s.precision() << ", recall " << s.recall() << " ("
            << s.true_positives << " found, " << s.false_positives << " false, " << s.misses << " missed; IoU >= 0.3)\n";
}

int run(const Options& o) {
  const std::vector<fs::path> images = images_of(o.input);
  const bool many = images.size() > 1 || fs::is_directory(o.input);
  require(!many || o.draw.empty() || !fs::path(o.draw).has_extension(),
          "--draw: with a folder of images, name a folder (one PNG per image), got " + o.draw);
  std::error_code same;
  for (const std::string& dir : {o.draw, o.out})
    require(!many || dir.empty() || !fs::equivalent(dir, o.input, same),
            "--draw/--out: " + dir + " is the --input folder; its images would be overwritten");
  std::vector<ThermalTruthImage> truth;
  const HoldOut h = parse_hold_out(o.hold_out, "--hold-out");
  require(o.hold_out.empty() || !o.truth.empty(), "--hold-out: needs --truth");
  if (!o.truth.empty()) truth = h.given ? fold_of(read_thermal_truth(o.truth), h.fold, h.folds, true) : read_thermal_truth(o.truth);
  ThermalDetectorParams p;
  p.backend = make_backend(o.backend);
  if (!o.model.empty()) p.model_path = o.model;
  const auto detector = ThermalPeopleDetector::create(p);
  WrittenOutputs written;
  std::error_code ec;
  for (const std::string& dir : {o.out, many ? o.draw : std::string()})
    if (!dir.empty() && !fs::is_directory(dir, ec)) {
      require_io(fs::create_directories(dir, ec), dir + ": cannot make the output folder");
      written.wrote(dir);
    }
  BoxScore score;
  int scored = 0;
  for (const fs::path& source : images) {
    const ThermalImage image = read_thermal_image(source.string(), o.kelvin_per_unit);
    const auto start = std::chrono::steady_clock::now();
    const ThermalDetections d = detector->detect(image);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    double kernel_ms = 0;
    for (const KernelTime& k : d.kernel_times) kernel_ms += k.ms;
    std::cerr << "vkpeople: " << source.filename().string() << ": " << d.people.size() << " people, " << ms
              << " ms (kernels " << kernel_ms << " ms)\n";
    const ThermalTruthImage* t = annotation_of(truth, source);
    if (t != nullptr) score += score_boxes(boxes_of(d), *t, 0.3), ++scored;
    const json j = image_json(source, image, d);
    if (!o.out.empty()) {
      const fs::path path = fs::path(o.out) / (source.stem().string() + ".json");
      write_file_atomically(path, j.dump(1) + "\n");
      written.wrote(path);
    } else if (o.truth.empty()) {
      std::cout << (o.json ? j.dump() : source.filename().string() + ": " + std::to_string(d.people.size()) + " people")
                << "\n";
    }
    if (!o.draw.empty()) {
      const std::string path = many ? (fs::path(o.draw) / (source.stem().string() + ".png")).string() : o.draw;
      draw(path, image, d, t);
      written.wrote(path);
    }
  }
  if (!o.truth.empty()) {
    require(scored > 0, "--truth: " + o.truth + " annotates none of the --input images" +
                            (h.given ? " in fold " + o.hold_out : std::string()));
    print_score(score, scored, o.json);
  }
  written.done();
  return 0;
}

CommandRunner add_thermal_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("thermal", "People in infrared images: filter bank, warm blobs, shape tests (seed 002)");
  cmd->add_option("--input", o->input, "an infrared image (PNG, JPEG, ...) or a folder of them")->required();
  cmd->add_option("--model", o->model, "thermal model (default: models/thermal.json)")->check(CLI::ExistingFile);
  cmd->add_option("--kelvin-per-unit", o->kelvin_per_unit,
                  "the images are radiometric: kelvin = value x this (the simulator's: 0.01); default 0: intensity")
      ->check(non_negative_number());
  cmd->add_flag("--json", o->json, "print JSON (one object per image, or the score with --truth)");
  cmd->add_option("--out", o->out, "write one DIR/<image>.json per image instead of printing")
      ->check(writable_output_folder());
  cmd->add_option("--draw", o->draw, "draw the people on the image: OUT.png, or a folder for a folder of images");
  cmd->add_option("--truth", o->truth, "box annotations (persons.json): score the images it annotates")
      ->check(CLI::ExistingFile);
  cmd->add_option("--hold-out", o->hold_out, "with --truth: score only fold K of N (K/N; image j in fold j % N)");
  add_backend_options(cmd, o->backend);
  return [o] { return run(*o); };
}

const CommandRegistration kRegistration("thermal", add_thermal_command);

}  // namespace
}  // namespace vkp::cli
