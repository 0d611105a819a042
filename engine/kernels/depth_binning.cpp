#include "engine/kernels/depth_binning.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/core/error.h"

namespace vkp {

namespace {

std::string number(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(v));
  return text;
}

}  // namespace

std::vector<float> DepthBinning::edges() const {
  validate();
  std::vector<float> e(static_cast<size_t>(bins) + 1);
  for (int i = 0; i <= bins; ++i) e[i] = min_m + static_cast<float>(i) * bin_m;
  return e;
}

void DepthBinning::validate() const {
  require(bins >= 1 && bins <= kMaxBins,
          "DepthBinning::bins: must be in [1, " + std::to_string(kMaxBins) + "], got " + std::to_string(bins));
  require(std::isnormal(bin_m) && bin_m > 0.0f && std::isfinite(1.0f / bin_m),
          "DepthBinning::bin_m: the bin width must be a positive normal number, got " + number(bin_m));
  require(std::isfinite(min_m), "DepthBinning::min_m: the first edge must be a finite number, got " + number(min_m));
  // The quantiser computes (z - min) / width: the whole span must be a finite float.
  require(std::isfinite(min_m + static_cast<float>(bins) * bin_m) && std::isfinite(static_cast<float>(bins) * bin_m),
          "DepthBinning::min_m: the edges overflow (first " + number(min_m) + ", width " + number(bin_m) + ")");
}

}  // namespace vkp
