#include "host/cli/commands.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <utility>

#include <opencv2/imgcodecs.hpp>

#include <vkpeople/io.hpp>
#include <vkpeople/log.hpp>

#include "engine/io/file_io.h"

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

namespace {

std::string finite_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size() && std::isfinite(v)) return "";
  return "must be a finite number, got '" + text + "'";
}

std::string unsigned_number(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t");
  if (first != std::string::npos && text[first] != '-' && text[first] != '+') {
    errno = 0;
    char* end = nullptr;
    std::strtoull(text.c_str(), &end, 0);
    if (errno == 0 && end == text.c_str() + text.size()) return "";
  }
  return "must be a whole number from 0 to 2^64 - 1, got '" + text + "'";
}

bool of_type(const CLI::Option& o, const std::string& type) { return o.get_type_name().rfind(type, 0) == 0; }

CLI::Validator number_where(bool (*holds)(double), const std::string& what) {
  return CLI::Validator(
      [holds, what](const std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (!text.empty() && end == text.c_str() + text.size() && holds(v)) return "";
        return "must be " + what + ", got '" + text + "'";
      },
      "");
}

}  // namespace

CLI::Validator positive_number() {
  return number_where([](double v) { return v > 0; }, "a positive number");
}

CLI::Validator non_negative_number() {
  return number_where([](double v) { return v >= 0; }, "a number that is not negative");
}

void check_numbers(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    if (of_type(*o, "FLOAT")) o->check(CLI::Validator(finite_number, ""));
    else if (of_type(*o, "UINT")) o->check(CLI::Validator(unsigned_number, ""));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) check_numbers(*sub);
}

void add_backend_options(CLI::App* cmd, BackendChoice& choice) {
  cmd->add_option("--backend", choice.name, "auto | cpu | vulkan")->check(CLI::IsMember({"auto", "cpu", "vulkan"}));
  cmd->add_option("--device", choice.device, "Vulkan device index (see vkpeople info)")->check(non_negative_number());
  cmd->add_option("--threads", choice.threads, "CPU backend threads (default 0: one per hardware thread)")
      ->check(CLI::Range(0, 1024));
}

namespace {

// Whether a file can be made in dir, found by making one: permission bits alone do not say it for
// root, a read-only mount or a folder such as /proc.
bool can_create_file_in(const std::filesystem::path& dir) {
  const std::filesystem::path probe = dir / (".vkpeople-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return false;
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

// "" when `dir` is a folder this process may write into, else why not.
std::string unwritable_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return "the folder " + dir.string() + " does not exist";
  if (!std::filesystem::is_directory(dir, ec)) return dir.string() + " is not a folder";
  if (!can_create_file_in(dir)) return "the folder " + dir.string() + " cannot be written";
  return "";
}

std::filesystem::path folder_of(const std::filesystem::path& p) {
  return p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path();
}

std::string output_file_problem(const std::string& path) {
  if (path == "-") return "";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return path + " is a folder, not a file";
  const std::string why = unwritable_folder(folder_of(path));
  return why.empty() ? "" : "cannot write " + path + ": " + why;
}

}  // namespace

CLI::Validator writable_output_file() { return CLI::Validator(output_file_problem, "FILE"); }

CLI::Validator writable_output_image() {
  return CLI::Validator(
      [](const std::string& path) -> std::string {
        if (std::string why = output_file_problem(path); !why.empty()) return why;
        if (cv::haveImageWriter(path)) return "";
        return "cannot write " + path + ": no image format has the extension '" +
               std::filesystem::path(path).extension().string() + "' (use .png)";
      },
      "IMAGE");
}

CLI::Validator writable_png_file() {
  return CLI::Validator(
      [](const std::string& path) -> std::string {
        if (std::string why = output_file_problem(path); !why.empty()) return why;
        return lower_extension(path) == ".png" ? "" : "must name a .png file, got '" + path + "'";
      },
      "FILE.png");
}

CLI::Validator writable_output_folder() {
  return CLI::Validator(
      [](const std::string& path) -> std::string {
        std::error_code ec;
        const std::filesystem::path p(path);
        const std::string why = unwritable_folder(std::filesystem::exists(p, ec) ? p : folder_of(p));
        return why.empty() ? "" : "cannot write into " + path + ": " + why;
      },
      "DIR");
}

void write_detections_or_stdout(const std::string& path, const DetectionsFile& file) {
  if (path == "-")
    std::cout << detections_to_json(file, 1) << "\n";
  else
    write_detections(path, file);
}

std::string in_flag_terms(std::string message) {
  // Longest names first where one contains another.
  static const std::pair<const char*, const char*> kFlags[] = {
      {" (set DetectorParams::floor)", "; give --ground a,b,c,d"},
      {"(DepthFrame::camera)", "(give --camera)"},
      {"(camera_path)", "(--camera)"},
      {"DetectorParams::model_path", "--model"},
      {"TrackingOptions::fps", "--fps"},
      {"TrackerOptions::low_score", "--low-score"},
      {"TrackerOptions::high_score", "--high-score"},
      {"TrackerOptions::accel_sigma", "--accel-sigma"},
      {"TrackerOptions::gate", "--gate"},
      {"TrackerOptions::max_unseen_s", "--max-unseen"},
      {"TrackerOptions::max_occluded_s", "--max-occluded"},
      {"TrackerOptions::coast_report_s", "--coast"},
      {"TrackerOptions::appearance_weight", "--appearance-weight"},
      {"MeasurementNoise::base_m", "--noise-base"},
      {"MeasurementNoise::per_range2", "--noise-range2"},
      {"PerturbOptions::drop", "--drop"},
      {"PerturbOptions::false_per_frame", "--false-per-frame"},
      {"PerturbOptions::jitter_m", "--jitter"},
      {"EvalOptions::min_visible", "--min-visible"},
      {"DepthBinning::bins", "--bins"},
      {"DepthBinning::bin_m", "--bin-width"},
      {"DepthBinning::min_m", "--min-depth"},
      {"TrackerOptions::birth_hits", "--birth-hits"},
      {"TrackerOptions::birth_window_s", "--birth-window"},
      {"SchedulerOptions::in_flight", "--in-flight"},
      {"SchedulerOptions::weak_fraction", "--weak"},
      {"RdsfParams::grid_step_m", "--grid-step"},
      {"RdsfParams::max_occluded", "--max-occluded"},
      {"RdsfParams::histogram_step", "--histogram-step"},
      {"StereoParams::max_disparity", "--max-disparity"},
      {"StereoParams::block", "--block"},
      {"StereoParams::foreground", "--foreground"},
      {"StereoParams::background", "--background"},
      {"BackendChoice::name", "--backend"},
      {"VulkanOptions::device_index", "--device"},
      {"VulkanOptions::local_size", "VKPEOPLE_LOCAL_SIZE"},
      {"TrainOptions::held_out", "--held-out"},
      {"TrainOptions::data", "--data"},
      {"TrainOptions::mining_rounds", "--mining-rounds"},
      {"TrainOptions::mined_per_frame", "--mined-per-frame"},
      {"TrainOptions::frame_step", "--frame-step"},
      {"TrainOptions::folds", "--folds"},
      {"TrainOptions::calibration_every", "--calibration-every"},
      {"TrainOptions::relative_bins", "--relative-bins"},
      {"BoostOptions::rounds", "--rounds"},
      {"BoostOptions::shrinkage", "--shrinkage"},
      {"TrainOptions::histogram_step", "--histogram-step"},
      {"CascadeOptions::keep_positives", "--cascade-keep"},
      {"CascadeOptions::margin", "--cascade-margin"},
      {"CascadeOptions::loss", "--cascade-loss"},
      {"CascadeOptions::stage_loss", "--stage-loss"},
      {"CascadeOptions::early_stage_loss", "--early-stage-loss"},
      {"SchedulerOptions::methods", "--method"},
      {"PeopleDetector::create", "--method"},
      {"Scenario::frames", "--frames"},
      {"write_dataset out_dir", "--out"},
      {"make_scenario name", "--scenario"},
  };
  for (const auto& [field, flag] : kFlags)
    for (size_t at = message.find(field); at != std::string::npos; at = message.find(field, at + 1))
      message.replace(at, std::char_traits<char>::length(field), flag);
  return message;
}

void log_to_stderr() {
  set_log_callback([](LogLevel level, std::string_view message) {
    if (level == LogLevel::Debug) return;
    std::cerr << "vkpeople: " << in_flag_terms(std::string(message)) << "\n";
  });
}

}  // namespace vkp::cli
