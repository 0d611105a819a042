#include "train/sim_datasets.h"

#include "engine/core/error.h"

namespace vkp {

std::vector<SimDataset> open_datasets(const std::vector<std::string>& dirs, const std::string& option) {
  std::vector<SimDataset> out;
  for (const auto& d : dirs) {
    require(is_dataset_dir(d), option + ": " + d + " is not a simulate dataset (no scenario.json)");
    out.push_back(open_dataset(d));
    require(out.back().truth.ground_plane.has_value(), option + ": " + d + "/truth.json has no ground_plane");
  }
  return out;
}

}  // namespace vkp
