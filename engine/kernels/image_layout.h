// How the stereo kernels hold images and disparity maps in backend buffers, shared by every
// stereo kernel (census, block matching, semi-global matching, background model, Y-D plane).
#pragma once
#include <cstddef>
#include <cstdint>

namespace vkp {

// A row-major image of width x height pixels, tightly packed (no row padding).
struct ImageShape {
  int width = 0;
  int height = 0;
  size_t pixels() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  bool operator==(const ImageShape&) const = default;
};

// Disparity maps store round(kDisparityScale * d) as uint16, 0 = no match: the same numbers as
// DESIGN.md's disparity PNG, so a map goes to a file without conversion.
constexpr int kDisparityScale = 16;

// Bytes of an 8-bit image (grey level, mask) in a buffer: one byte per pixel, padded to a whole
// 32-bit word because shaders address buffers in words.
inline size_t gray_bytes(size_t pixels) { return (pixels + 3) / 4 * 4; }

// Bytes of a uint16 map (disparity): two pixels per word, padded to a whole word.
inline size_t disparity_bytes(size_t pixels) { return (pixels + 1) / 2 * 4; }

}  // namespace vkp
