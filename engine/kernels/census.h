// The census code the stereo matchers compare (census_transform in engine/kernels/backend.h): which
// neighbours a pixel is compared with, and how the bits sit in a buffer.
#pragma once
#include <cstddef>
#include <cstdint>

namespace vkp {

// A 9x7 window (4 columns either side, 3 rows above and below) minus its centre gives 62
// comparisons: the largest dense window whose code fits two 32-bit words, wide enough to tell
// apart the low-texture surfaces of the Middlebury scenes, and the window most SGM
// implementations on GPUs use (Hernandez-Juarez et al. 2016), so figures compare.
constexpr int kCensusRadiusX = 4;
constexpr int kCensusRadiusY = 3;
constexpr int kCensusBits = (2 * kCensusRadiusX + 1) * (2 * kCensusRadiusY + 1) - 1;  // 62
constexpr int kCensusWords = 2;

// Bytes of the census codes of `pixels` pixels: kCensusWords uint32 per pixel.
inline size_t census_bytes(size_t pixels) { return pixels * kCensusWords * sizeof(uint32_t); }

}  // namespace vkp
