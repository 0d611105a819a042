// The SAD matcher's prefilter: OpenCV StereoBM's x-Sobel response, capped, so that window costs
// compare intensity edges rather than absolute brightness (the two cameras' gains differ).
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/image_layout.h"

namespace vkp::cpu {

// filtered(x, y) = clamp(Sx, -cap, cap) + cap, Sx = I(x+1,y-1) + 2 I(x+1,y) + I(x+1,y+1)
// - I(x-1,y-1) - 2 I(x-1,y) - I(x-1,y+1), coordinates clamped to the image. Bytes past the last
// pixel (word padding) are written as 0.
void stereo_prefilter(std::span<const uint8_t> image, const ImageShape& shape, int cap, std::span<uint8_t> filtered, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
