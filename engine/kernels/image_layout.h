// How the stereo kernels hold images and disparity maps in backend buffers, shared by every
// stereo kernel (census, block matching, semi-global matching, background model, Y-D plane).
#pragma once
#include <cstddef>
#include <cstdint>

#include <vkpeople/frames.hpp>

namespace vkp {

// Bytes of an 8-bit image (grey level, mask) in a buffer: one byte per pixel, padded to a whole
// 32-bit word because shaders address buffers in words.
inline size_t gray_bytes(size_t pixels) { return (pixels + 3) / 4 * 4; }

// Bytes of a uint16 map (disparity): two pixels per word, padded to a whole word.
inline size_t disparity_bytes(size_t pixels) { return (pixels + 1) / 2 * 4; }

}  // namespace vkp
