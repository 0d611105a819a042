#include <vkpeople/io.hpp>

#include <glob.h>

#include <algorithm>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/io/file_io.h"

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

}  // namespace

FrameSource::FrameSource(const std::string& input, const std::optional<std::string>& camera_path)
    : camera_(camera_path) {
  std::error_code ec;
  if (fs::is_directory(input, ec) && is_dataset_dir(input)) {
    const SimDataset d = open_dataset(input);
    for (const auto& f : d.frames) {
      if (!f.has("depth")) continue;
      paths_.push_back(f.path("depth"));
      numbers_.push_back(f.index);
    }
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
    paths_ = {input};
  }
}

DepthFrame FrameSource::load(size_t i) const { return load_depth_frame(paths_.at(i), camera_); }

}  // namespace vkp
