// Where a detector's model file is: DetectorParams::model_path, else models_dir / "<name>.json".
#pragma once
#include <filesystem>
#include <string>

#include <vkpeople/detector.hpp>

#include "engine/core/error.h"

namespace vkp {

inline std::filesystem::path model_file(const DetectorParams& p, const std::string& name) {
  if (!p.model_path.empty()) return p.model_path;
  require(!p.models_dir.empty(), "DetectorParams::model_path: not set, and no DetectorParams::models_dir to find " +
                                     name + ".json in");
  return p.models_dir / (name + ".json");
}

}  // namespace vkp
