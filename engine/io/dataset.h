// Reading a dataset written by `vkpeople simulate` back, for training and detection: its camera
// setup, its truth, and each frame's files by kind.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "engine/geometry/camera.h"
#include "engine/core/detections.h"

namespace vkp {

struct SimFrameFiles {
  int index = 0;
  std::map<std::string, std::string> files;  // kind ("depth", "color", "left", ...) -> full path

  // The path of one kind; throws Error naming the frame and kind when the dataset has none.
  const std::string& path(const std::string& kind) const;
  bool has(const std::string& kind) const { return files.count(kind) != 0; }
};

struct SimDataset {
  std::string dir;
  std::string scenario;
  unsigned long long seed = 0;
  double fps = 0;
  std::vector<std::string> sensors;
  CameraSetup camera;
  DetectionsFile truth;
  std::vector<SimFrameFiles> frames;
  // Person-free views (stereo scenarios): kind ("background_left", "background_right") -> path.
  std::map<std::string, std::string> background;
};

// Throws Error naming the folder, or the file that is missing or malformed.
SimDataset open_dataset(const std::string& dir);

// Whether dir looks like a simulate dataset (has scenario.json): `detect` can tell it from a
// folder of images.
bool is_dataset_dir(const std::string& dir);

}  // namespace vkp
