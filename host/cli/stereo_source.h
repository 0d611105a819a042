// The stereo frames `detect --method template|stereo-segments|stereo-thermal` reads: a simulate
// dataset's left/right views (and thermal image, where it has one) with its person-free views and
// camera setup, or (template) one pair of files with --background and --camera.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

namespace vkp::cli {

class StereoSource {
 public:
  // A dataset folder made by `simulate` (a stereo scenario). camera: overrides its camera.yml.
  // with_background: its person-free views are read (and required), for subtraction stereo.
  static StereoSource dataset(const std::string& dir, const std::optional<std::string>& camera, bool with_background);
  // One pair and the person-free pair; camera: the rig's file (needs a stereo section).
  static StereoSource files(const std::string& left, const std::string& right, const std::string& background_left,
                            const std::string& background_right, const std::string& camera);

  size_t size() const { return lefts_.size(); }
  SensorFrame load_frame(size_t i) const;
  const StereoPair& background() const { return background_; }  // empty where not read
  const CameraSetup& camera() const { return camera_; }
  int frame_number(size_t i) const { return numbers_.at(i); }
  std::string name(size_t i) const;
  const std::string& path(size_t i) const { return lefts_.at(i); }
  std::optional<double> time_s(size_t i) const;

 private:
  std::vector<std::string> lefts_, rights_, thermals_;  // thermals_: "" where a frame has none
  std::vector<int> numbers_;
  std::vector<double> times_;
  StereoPair background_;
  CameraSetup camera_;
};

}  // namespace vkp::cli
