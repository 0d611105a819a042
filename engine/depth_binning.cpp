#include "engine/depth_binning.h"

#include <cmath>
#include <string>

#include "engine/error.h"

namespace vkp {

std::vector<float> DepthBinning::edges() const {
  validate();
  std::vector<float> e(static_cast<size_t>(bins) + 1);
  for (int i = 0; i <= bins; ++i) e[i] = min_m + static_cast<float>(i) * bin_m;
  return e;
}

void DepthBinning::validate() const {
  require(bins >= 1 && bins <= kMaxBins,
          "depth binning: bins must be in [1, " + std::to_string(kMaxBins) + "], got " + std::to_string(bins));
  require(std::isfinite(min_m) && std::isfinite(bin_m) && bin_m > 0.0f,
          "depth binning: bin width must be positive and finite, got " + std::to_string(bin_m));
}

}  // namespace vkp
