// What `detect --input PATH` can name, as one list of depth frames: a single .pcd or depth .png,
// a folder of them, a shell pattern (frames/*.png), or a dataset folder made by `simulate`
// (its depth frames with its camera file).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "engine/core/depth_frame.h"

namespace vkp {

class FrameSource {
 public:
  // Throws Error naming `input` when it matches nothing loadable.
  FrameSource(const std::string& input, const std::optional<std::string>& camera_path);

  size_t size() const { return paths_.size(); }
  const std::string& path(size_t i) const { return paths_.at(i); }
  // Frame i with its camera; Error naming the file on bad input.
  DepthFrame load(size_t i) const;
  // Frame number to report: the dataset's own index, else the position in the list.
  int frame_number(size_t i) const { return numbers_.empty() ? static_cast<int>(i) : numbers_.at(i); }
  bool is_dataset() const { return dataset_; }

 private:
  std::vector<std::string> paths_;
  std::vector<int> numbers_;
  std::optional<std::string> camera_;
  bool dataset_ = false;
};

}  // namespace vkp
