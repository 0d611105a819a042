#include "engine/kernels/depth_binning.h"

#include <cmath>
#include <string>

#include "engine/core/error.h"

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
  require(std::isfinite(min_m) && std::isnormal(bin_m) && bin_m > 0.0f && std::isfinite(1.0f / bin_m),
          "depth binning: bin width must be a positive normal number, got " + std::to_string(bin_m));
  // The quantiser computes (z - min) / width: the whole span must be a finite float.
  require(std::isfinite(min_m + static_cast<float>(bins) * bin_m) && std::isfinite(static_cast<float>(bins) * bin_m),
          "depth binning: edges overflow (min " + std::to_string(min_m) + ", width " + std::to_string(bin_m) + ")");
}

}  // namespace vkp
