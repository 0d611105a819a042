#include "host/cli/written_outputs.h"

namespace vkp::cli {

WrittenOutputs::~WrittenOutputs() {
  for (auto it = paths_.rbegin(); it != paths_.rend(); ++it) {
    std::error_code ec;  // a destructor: what cannot be removed stays
    std::filesystem::remove_all(*it, ec);
  }
}

void WrittenOutputs::wrote(const std::filesystem::path& path) {
  const std::lock_guard<std::mutex> lock(mutex_);
  paths_.push_back(path);
}

void WrittenOutputs::done() {
  const std::lock_guard<std::mutex> lock(mutex_);
  paths_.clear();
}

}  // namespace vkp::cli
