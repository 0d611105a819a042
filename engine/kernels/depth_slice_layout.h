// Seed 003's per-pixel steps as the depth-slice kernels compute them: depth converted to an 8-bit
// code over [near, far] (eq. 1), the histogram of the codes, and the masks of the histogram's
// slices. The code arithmetic is written once here (depth_slice_code) and followed by the shader
// step for step, so both backends give the same code for every reading.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "engine/kernels/image_layout.h"

namespace vkp {

// Codes 1..255 are depths inside (near, far); 0 is a pixel without a reading or out of range.
constexpr int kSliceBins = 256;
// A pixel's slice mask is one 32-bit word: bit k is set when its code lies in slice k.
constexpr int kMaxSlices = 32;

struct DepthSliceParams {
  ImageShape image;
  float near_m = 1.0f;  // psi of eq. 1
  float far_m = 9.0f;   // gamma of eq. 1
  // Throws Error unless 0 < near_m < far_m <= 100 m, both finite.
  void validate() const;
  // kSliceBins / ((far - near) * 1000): codes per millimetre, rounded once to float on the host
  // so that both backends multiply by the same number.
  float codes_per_mm() const;
};

// Eq. 1 on one reading: mm = z * 1000; 0 unless near*1000 < mm < far*1000, else
// floor((mm - near*1000) * codes_per_mm) clamped to 1..255 (the bin just above near, which
// eq. 1 maps to 0, the value of a discarded pixel, joins code 1). Every step is one correctly
// rounded float operation.
uint8_t depth_slice_code(float z, float near_mm, float far_mm, float codes_per_mm);

// A slice: the codes lo..hi, inclusive.
struct SliceRange {
  uint32_t lo = 0, hi = 0;
};

// The mask word of every code: bit k set for the codes 1..255 inside slices[k] (at most
// kMaxSlices), code 0 in none. Both backends look a pixel's word up in it.
std::array<uint32_t, kSliceBins> slice_words(std::span<const SliceRange> slices);

// Bytes of the slice-mask image: one word per pixel.
inline size_t slice_mask_bytes(size_t pixels) { return pixels * 4; }
// Bytes of the code histogram: kSliceBins words.
constexpr size_t kSliceHistogramBytes = kSliceBins * 4;

}  // namespace vkp
