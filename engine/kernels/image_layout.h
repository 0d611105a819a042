// How the image kernels hold images and disparity maps in backend buffers, shared by every
// stereo kernel (census, block matching, semi-global matching, background model, Y-D plane), and
// the largest image any kernel takes (the depth kernels' too).
#pragma once
#include <cstddef>
#include <cstdint>

#include <vkpeople/frames.hpp>

namespace vkp {

// 16384 per side keeps pixel counts times any per-pixel factor the image kernels use (16 x 256
// disparities, 8 bytes of background state, census words) inside the uint32 invocation counts
// and loop counters of the shaders, and every size product (an integral histogram's words
// included) far from size_t's range. Every kernel's shape check uses it
// (checks::check_image_shape in engine/kernels/backend_checks.h).
constexpr int kMaxImageSide = 16384;

// Bytes of an 8-bit image (grey level, mask) in a buffer: one byte per pixel, padded to a whole
// 32-bit word because shaders address buffers in words.
inline size_t gray_bytes(size_t pixels) { return (pixels + 3) / 4 * 4; }

// Bytes of a uint16 map (disparity): two pixels per word, padded to a whole word.
inline size_t disparity_bytes(size_t pixels) { return (pixels + 1) / 2 * 4; }

}  // namespace vkp
