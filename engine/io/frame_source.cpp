#include <vkpeople/io.hpp>

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/json_text.h"

namespace vkp {

namespace fs = std::filesystem;

namespace {

bool loadable(const std::string& p) {
  const std::string ext = lower_extension(p);
  return ext == ".pcd" || ext == ".png";
}

std::vector<std::string> folder_frames(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && loadable(e.path().string())) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> pattern_frames(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (size_t i = 0; i < g.gl_pathc; ++i)
      if (loadable(g.gl_pathv[i])) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  return out;  // glob sorts
}

std::optional<double> list_time(const nlohmann::json& frame, const std::string& where) {
  if (!frame.contains("time_s") || frame["time_s"].is_null()) return std::nullopt;
  require_io(frame["time_s"].is_number(), where + ": \"time_s\" must be a number (seconds) or null");
  return frame["time_s"].get<double>();
}

std::string list_string(const nlohmann::json& frame, const char* key, const std::string& where) {
  require_io(frame.contains(key) && frame[key].is_string() && !frame[key].get<std::string>().empty(),
             where + ": \"" + key + "\" must be a non-empty string");
  return frame[key].get<std::string>();
}

}  // namespace

void FrameSource::read_frame_list(const std::string& list) {
  const nlohmann::json j = read_json_file(list);
  require_io(j.is_object() && j.contains("frames") && j["frames"].is_array() && !j["frames"].empty(),
             list + ": a frame list needs a non-empty \"frames\" array");
  const fs::path dir = fs::path(list).parent_path();
  for (size_t k = 0; k < j["frames"].size(); ++k) {
    const nlohmann::json& f = j["frames"][k];
    const std::string where = list + ": frames[" + std::to_string(k) + "]";
    require_io(f.is_object(), where + ": must be an object");
    paths_.push_back((dir / list_string(f, "depth", where)).string());
    cameras_.push_back((dir / list_string(f, "camera", where)).string());
    names_.push_back(f.contains("name") && f["name"].is_string() ? f["name"].get<std::string>()
                                                                   : fs::path(paths_.back()).filename().string());
    times_.push_back(list_time(f, where));
  }
  if (std::none_of(times_.begin(), times_.end(), [](const auto& t) { return t.has_value(); })) times_.clear();
}

// Each depth frame's time and, for a camera that moves, its pose, from the dataset's truth.
void FrameSource::read_dataset_frames(const SimDataset& d) {
  std::map<int, const FrameDetections*> truth;
  for (const auto& f : d.truth.frames) truth[f.frame] = &f;
  for (const auto& f : d.frames) {
    if (!f.has("depth")) continue;
    paths_.push_back(f.path("depth"));
    colours_.push_back(f.has("color") ? f.path("color") : "");
    numbers_.push_back(f.index);
    const auto it = truth.find(f.index);
    // Datasets written before truth carried time_s: the simulator's frame / fps.
    const std::optional<double> by_rate = d.fps > 0 ? std::optional<double>(f.index / d.fps) : std::nullopt;
    times_.push_back(it != truth.end() && it->second->time_s ? it->second->time_s : by_rate);
    poses_.push_back(it == truth.end() ? std::nullopt : it->second->camera_to_world);
  }
  const auto given = [](const auto& v) { return v.has_value(); };
  if (std::none_of(times_.begin(), times_.end(), given)) times_.clear();
  if (std::none_of(poses_.begin(), poses_.end(), given)) poses_.clear();
}

FrameSource::FrameSource(const std::string& input, const std::optional<std::string>& camera_path)
    : camera_(camera_path) {
  std::error_code ec;
  if (fs::is_directory(input, ec) && is_dataset_dir(input)) {
    const SimDataset d = open_dataset(input);
    read_dataset_frames(d);
    require_io(!paths_.empty(), input + ": the dataset has no depth frames (scenario " + d.scenario + ")");
    if (!camera_) camera_ = (fs::path(input) / "camera.yml").string();
  } else if (fs::is_directory(input, ec)) {
    paths_ = folder_frames(input);
    require_io(!paths_.empty(), input + ": no .pcd or .png files in this folder");
  } else if (input.find_first_of("*?[") != std::string::npos) {
    paths_ = pattern_frames(input);
    require_io(!paths_.empty(), input + ": the pattern matches no .pcd or .png file");
  } else {
    require_io(file_exists(input), input + ": no such file");
    if (lower_extension(input) == ".json") read_frame_list(input);
    else paths_ = {input};
  }
}

std::optional<std::string> FrameSource::camera_of(size_t i) const {
  if (!cameras_.empty()) return cameras_.at(i);
  return camera_;
}

std::string FrameSource::name(size_t i) const {
  if (!names_.empty()) return names_.at(i);
  return fs::path(paths_.at(i)).filename().string();
}

DepthFrame FrameSource::load(size_t i) const { return load_depth_frame(paths_.at(i), camera_of(i)); }

std::optional<double> FrameSource::time_s(size_t i) const {
  if (times_.empty()) return std::nullopt;
  return times_.at(i);
}

namespace {

// A dataset's colour image, rendered from the depth camera itself, as the depth's registered RGB.
void add_registered_colour(DepthFrame& depth, const std::string& path) {
  ColorImage c = read_color_image(path);
  require_io(c.shape.width == depth.width && c.shape.height == depth.height,
             path + ": the colour image is not the depth frame's size");
  depth.rgb = std::move(c.rgb);
}

}  // namespace

std::optional<Pose> FrameSource::camera_to_world(size_t i) const {
  if (poses_.empty()) return std::nullopt;
  return poses_.at(i);
}

SensorFrame FrameSource::load_frame(size_t i) const {
  const std::optional<std::string> camera = camera_of(i);
  SensorFrame f = SensorFrame::from_depth(load(i), time_s(i).value_or(0.0));
  if (camera) {
    CameraSetup setup = read_camera_setup(*camera);
    setup.depth = f.camera.depth;  // the intrinsics the frame was read with
    f.camera = std::move(setup);
  }
  if (const std::optional<Pose> pose = camera_to_world(i)) f.camera.camera_to_world = *pose;
  if (!colours_.empty() && !colours_.at(i).empty()) add_registered_colour(*f.depth, colours_[i]);
  return f;
}

}  // namespace vkp
