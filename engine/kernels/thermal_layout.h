// How the thermal filter bank (METHODS.md C.7, eq. 44) holds its data: the thermal image as one
// uint16 per pixel (raw counts, kelvin x 100 for a radiometric camera, or 8-bit intensity widened),
// the bank as a table of filters, and the filtered image as one float per pixel.
#pragma once
#include <cstddef>
#include <cstdint>

#include "engine/kernels/image_layout.h"

namespace vkp {

constexpr int kMaxThermalFilters = 8;

// G(I) = (high - low) exp(-(I - mean)^2 / spread^2) + low where |I - mean| < spread, else 0:
// a Gaussian on the pixel's value, clipped at one spread, lifted to `low` inside.
struct ThermalFilter {
  float mean = 0, spread = 1, low = 0, high = 1;
};
static_assert(sizeof(ThermalFilter) == 16);

// The thermal image: uint16 per pixel, packed two per word (disparity_bytes).
inline size_t thermal_image_bytes(size_t pixels) { return disparity_bytes(pixels); }
// The filtered image: float per pixel.
inline size_t thermal_response_bytes(size_t pixels) { return pixels * 4; }

struct ThermalFilterParams {
  ImageShape image;
  int filters = 0;  // entries of the bank buffer, 1..kMaxThermalFilters
};

}  // namespace vkp
