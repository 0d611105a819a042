#include "kernels_cpu/integral_image.h"

#include <cstring>

#include "engine/core/error.h"

namespace vkp::cpu {

void integral_image(std::span<const uint8_t> plane_bytes, const IntegralImageParams& p, std::span<uint32_t> out,
                    ThreadPool* pool) {
  const int w = p.image.width, h = p.image.height;
  const size_t stride = static_cast<size_t>(w) + 1;
  const bool sixteen = p.input == IntegralInput::Plane16;
  require(plane_bytes.size() >= p.image.pixels() * (sixteen ? 2 : 1) && out.size() >= stride * (h + 1),
          "integral_image: buffer too small");
  const auto value = [&](size_t i) -> uint32_t {
    if (!sixteen) return plane_bytes[i];
    uint16_t v;
    std::memcpy(&v, plane_bytes.data() + 2 * i, 2);
    return v;
  };
  // Rows first (each row's running sum, independent), then the columns down, as the shader's two
  // passes: the same additions in the same order, so the same words.
  for (size_t x = 0; x < stride; ++x) out[x] = 0;
  parallel_for(pool, static_cast<size_t>(h), 32, [&](size_t y0, size_t y1) {
    for (size_t y = y0; y < y1; ++y) {
      uint32_t run = 0;
      out[(y + 1) * stride] = 0;
      for (int x = 0; x < w; ++x) {
        run += value(y * w + x);
        out[(y + 1) * stride + x + 1] = run;
      }
    }
  });
  parallel_for(pool, stride, 64, [&](size_t x0, size_t x1) {
    for (int y = 1; y <= h; ++y)
      for (size_t x = x0; x < x1; ++x) out[y * stride + x] += out[(y - 1) * stride + x];
  });
}

}  // namespace vkp::cpu
