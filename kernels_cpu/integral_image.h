// The integral image of an 8- or 16-bit plane (engine/kernels/template_layout.h has the layout):
// any rectangle's sum in four lookups, which makes a window's column and row sums cost one
// lookup pair per bin instead of one per pixel.
#pragma once
#include <cstdint>
#include <span>

#include "engine/kernels/template_layout.h"
#include "kernels_cpu/thread_pool.h"

namespace vkp::cpu {

// out[(y) * (width + 1) + x] = sum of plane[r][c] for r < y, c < x (integral_image_bytes / 4
// words). The plane is read as p.input says: one byte or one uint16 per pixel.
void integral_image(std::span<const uint8_t> plane_bytes, const IntegralImageParams& p, std::span<uint32_t> out,
                    ThreadPool* pool = nullptr);

// The sum over [x0, x1) x [y0, y1) of an integral image of an image `width` pixels wide.
inline uint32_t rect_sum(std::span<const uint32_t> integral, int width, int x0, int y0, int x1, int y1) {
  const size_t stride = static_cast<size_t>(width) + 1;
  return integral[y1 * stride + x1] - integral[y0 * stride + x1] - integral[y1 * stride + x0] +
         integral[y0 * stride + x0];
}

}  // namespace vkp::cpu
