#include "host/cli/stereo_source.h"

#include <filesystem>

#include <vkpeople/io.hpp>

#include "engine/core/error.h"

namespace vkp::cli {

namespace {

CameraSetup stereo_setup(const std::string& path) {
  CameraSetup setup = read_camera_setup(path);
  require_io(setup.stereo.has_value(), path + ": the camera file has no stereo section (baseline)");
  return setup;
}

}  // namespace

StereoSource StereoSource::dataset(const std::string& dir, const std::optional<std::string>& camera,
                                   bool with_background) {
  const SimDataset d = open_dataset(dir);
  StereoSource s;
  for (const SimFrameFiles& f : d.frames) {
    if (!f.has("left") || !f.has("right")) continue;
    s.lefts_.push_back(f.path("left"));
    s.rights_.push_back(f.path("right"));
    s.thermals_.push_back(f.has("thermal") ? f.path("thermal") : std::string());
    s.numbers_.push_back(f.index);
    s.times_.push_back(d.fps > 0 ? f.index / d.fps : 0.0);
  }
  require_io(!s.lefts_.empty(), dir + ": the dataset has no stereo views (scenario " + d.scenario + ")");
  if (with_background) s.background_ = read_background_views(d);
  s.camera_ = camera ? stereo_setup(*camera) : d.camera;
  require_io(s.camera_.stereo.has_value(), dir + ": the dataset's camera setup has no stereo rig");
  return s;
}

StereoSource StereoSource::files(const std::string& left, const std::string& right,
                                 const std::string& background_left, const std::string& background_right,
                                 const std::string& camera) {
  StereoSource s;
  s.lefts_ = {left};
  s.rights_ = {right};
  s.numbers_ = {0};
  s.background_ = read_stereo_pair(background_left, background_right);
  s.camera_ = stereo_setup(camera);
  return s;
}

SensorFrame StereoSource::load_frame(size_t i) const {
  SensorFrame f;
  f.stereo = read_stereo_pair(lefts_.at(i), rights_.at(i));
  const ImageShape shape = f.stereo->left.shape;
  require_io(background_.left.shape.pixels() == 0 || shape == background_.left.shape,
             lefts_[i] + ": the view is " + std::to_string(shape.width) + "x" + std::to_string(shape.height) +
                 ", the person-free views " + std::to_string(background_.left.shape.width) + "x" +
                 std::to_string(background_.left.shape.height));
  require_io(camera_.stereo->left.width() == shape.width && camera_.stereo->left.height() == shape.height,
             lefts_[i] + ": the view is not the size the camera file gives");
  f.camera = camera_;
  if (!thermals_.empty() && !thermals_.at(i).empty())
    f.thermal = read_thermal_image(thermals_[i], kSimulatorKelvinPerUnit);
  f.timestamp_s = time_s(i).value_or(0.0);
  f.source = lefts_[i];
  return f;
}

std::string StereoSource::name(size_t i) const { return std::filesystem::path(lefts_.at(i)).filename().string(); }

std::optional<double> StereoSource::time_s(size_t i) const {
  if (times_.empty()) return std::nullopt;
  return times_.at(i);
}

}  // namespace vkp::cli
