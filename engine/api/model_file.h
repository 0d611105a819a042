// Where a detector's model file is: DetectorParams::model_path, else models_dir / "<name>.json";
// and the model read from it, its errors named as the parameter's.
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

// read(path) of the detector's model file; an Error it throws is prefixed with
// "DetectorParams::model_path: ".
template <class Read>
auto read_model_file(const DetectorParams& p, const std::string& name, Read read) {
  const std::filesystem::path path = model_file(p, name);
  try {
    return read(path.string());
  } catch (const Error& e) {
    throw Error("DetectorParams::model_path: " + std::string(e.what()), e.code());
  }
}

}  // namespace vkp
