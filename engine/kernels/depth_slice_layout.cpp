#include "engine/kernels/depth_slice_layout.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "engine/core/error.h"

namespace vkp {

void DepthSliceParams::validate() const {
  require(std::isfinite(near_m) && std::isfinite(far_m) && near_m > 0 && near_m < far_m && far_m <= 100.0f,
          "depth slices: need 0 < near_m < far_m <= 100 m, got " + std::to_string(near_m) + " and " +
              std::to_string(far_m));
}

float DepthSliceParams::codes_per_mm() const {
  return static_cast<float>(kSliceBins / ((static_cast<double>(far_m) - near_m) * 1000.0));
}

uint8_t depth_slice_code(float z, float near_mm, float far_mm, float codes_per_mm) {
  // A reading is a positive, normal, finite float, tested on the bits as the shader must.
  const uint32_t u = std::bit_cast<uint32_t>(z);
  const uint32_t e = (u >> 23) & 0xffu;
  if ((u >> 31) != 0 || e == 0 || e == 0xffu) return 0;
  const float mm = z * 1000.0f;
  if (!(mm > near_mm) || !(mm < far_mm)) return 0;
  const float code = std::floor((mm - near_mm) * codes_per_mm);
  if (code < 1.0f) return 1;
  if (code > 255.0f) return 255;
  return static_cast<uint8_t>(code);
}

std::array<uint32_t, kSliceBins> slice_words(std::span<const SliceRange> slices) {
  std::array<uint32_t, kSliceBins> word{};
  for (size_t k = 0; k < slices.size() && k < static_cast<size_t>(kMaxSlices); ++k)
    for (uint32_t c = std::max<uint32_t>(1, slices[k].lo); c <= slices[k].hi && c < static_cast<uint32_t>(kSliceBins); ++c)
      word[c] |= 1u << k;
  return word;
}

}  // namespace vkp
