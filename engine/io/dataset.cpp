#include <vkpeople/io.hpp>

#include <cctype>
#include <climits>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/json_text.h"
#include "engine/io/printable_text.h"

namespace vkp {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string& SimFrameFiles::path(const std::string& kind) const {
  const auto it = files.find(kind);
  require_io(it != files.end(), "frame " + std::to_string(index) + ": the dataset has no " + kind + " images");
  return it->second;
}

bool is_dataset_dir(const std::string& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::exists(fs::path(dir) / "scenario.json", ec);
}

namespace {

// A name that a file name is made from: letters, digits, '_' and `also`, none of "/" or "..":
// the dataset's files stay in its folder, and messages that quote them stay one line.
bool is_plain_name(const std::string& name, const std::string& also = "") {
  if (name.empty() || name == "." || name == "..") return false;
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && also.find(c) == std::string::npos) return false;
  return true;
}

json read_scenario(const fs::path& path) {
  const json j = read_json_file(path.string());
  if (j.is_object() && j.contains("cameras") && j["cameras"].is_array()) {
    std::string folders;
    for (const auto& c : j["cameras"]) {
      const std::string name = printable(c.is_string() ? c.get<std::string>() : c.dump(), 64);
      folders += (folders.empty() ? "" : ", ") + (path.parent_path() / name).string();
    }
    throw io_error(path.parent_path().string() + ": a dataset of " + std::to_string(j["cameras"].size()) +
                   " cameras; each camera's folder is a dataset of its own (" + folders + ")");
  }
  for (const char* key : {"scenario", "seed", "frames", "fps", "sensors", "frame_files"})
    require_io(j.contains(key), path.string() + ": missing \"" + key + "\"");
  require_io(j["seed"].is_number_unsigned(), path.string() + ": \"seed\" must be a non-negative integer");
  require_io(j["frames"].is_number_unsigned() && j["frames"].get<unsigned long long>() >= 1 &&
                 j["frames"].get<unsigned long long>() <= INT_MAX,
             path.string() + ": \"frames\" must be a positive integer");
  require_io(j["frame_files"].is_array(), path.string() + ": \"frame_files\" must be an array");
  for (const auto& kind : j["frame_files"])
    require_io(kind.is_string() && is_plain_name(kind.get<std::string>()),
               path.string() + ": \"frame_files\" must hold the kinds' names (strings of letters, digits, '_')");
  if (j.contains("background_files")) {
    require_io(j["background_files"].is_object(), path.string() + ": \"background_files\" must be an object");
    for (const auto& [kind, name] : j["background_files"].items())
      require_io(name.is_string() && is_plain_name(name.get<std::string>(), "._-"),
                 path.string() + ": \"background_files\": \"" + printable(kind) + "\" must name a file of the folder");
  }
  return j;
}

std::string frame_name(int frame, const std::string& kind) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%06d_%s.png", frame, kind.c_str());
  return buf;
}

}  // namespace

SimDataset open_dataset(const std::string& dir) {
  std::error_code ec;
  require_io(fs::is_directory(dir, ec), dir + ": no such dataset folder");
  const fs::path root(dir);
  require_io(fs::exists(root / "scenario.json", ec), dir + ": not a simulate dataset (no scenario.json)");
  const json j = read_scenario(root / "scenario.json");
  SimDataset d;
  d.dir = dir;
  try {
    d.scenario = j["scenario"].get<std::string>();
    d.seed = j["seed"].get<unsigned long long>();
    d.fps = j["fps"].get<double>();
    d.sensors = j["sensors"].get<std::vector<std::string>>();
  } catch (const json::exception& e) {
    throw io_error((root / "scenario.json").string() + ": " + e.what());
  }
  d.camera = read_camera_setup((root / "camera.yml").string());
  d.truth = read_detections((root / "truth.json").string());
  const int frames = j["frames"].get<int>();
  require_io(static_cast<int>(d.truth.frames.size()) == frames,
          (root / "truth.json").string() + ": has " + std::to_string(d.truth.frames.size()) + " frames, scenario.json says " +
              std::to_string(frames));
  for (int i = 0; i < frames; ++i) {
    SimFrameFiles f;
    f.index = i;
    for (const auto& kind : j["frame_files"]) {
      const fs::path p = root / frame_name(i, kind.get<std::string>());
      require_io(fs::is_regular_file(p, ec), p.string() + ": missing from dataset " + dir);
      f.files[kind.get<std::string>()] = p.string();
    }
    d.frames.push_back(std::move(f));
  }
  if (j.contains("background_files")) {
    for (const auto& [kind, name] : j["background_files"].items()) {
      const fs::path p = root / name.get<std::string>();
      require_io(fs::is_regular_file(p, ec), p.string() + ": missing from dataset " + dir);
      d.background[kind] = p.string();
    }
  }
  return d;
}

SensorFrame read_dataset_stereo_frame(const SimDataset& d, size_t i) {
  const SimFrameFiles& files = d.frames.at(i);
  SensorFrame f;
  f.stereo = read_stereo_pair(files.path("left"), files.path("right"));
  if (files.has("thermal")) f.thermal = read_thermal_image(files.path("thermal"), kSimulatorKelvinPerUnit);
  f.camera = d.camera;
  f.source = files.path("left");
  return f;
}

StereoPair read_background_views(const SimDataset& d) {
  require_io(d.background.count("background_left") != 0 && d.background.count("background_right") != 0,
             d.dir + ": the dataset has no person-free views (background_left.png, background_right.png)");
  return read_stereo_pair(d.background.at("background_left"), d.background.at("background_right"));
}

}  // namespace vkp
