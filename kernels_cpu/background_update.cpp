#include "kernels_cpu/background_update.h"

#include <algorithm>

#include "engine/core/error.h"
#include "kernels_cpu/background_classify.h"

namespace vkp::cpu {

void background_update(std::span<const uint8_t> image, std::span<const uint8_t> labels,
                       const BackgroundKernelParams& p, std::span<uint32_t> state, ThreadPool* pool) {
  const size_t pixels = p.shape.pixels();
  const size_t C = static_cast<size_t>(p.channels);
  require(image.size() >= pixels * C && labels.size() >= pixels && state.size() >= pixels * C * kBackgroundStateWords,
          "background_update: buffers smaller than the image");
  const auto var_min = static_cast<int32_t>(p.var_min_q8), var_max = static_cast<int32_t>(p.var_max_q8);
  parallel_for(pool, pixels, 4096, [&](size_t first, size_t end) {
    for (size_t px = first; px < end; ++px) {
      const auto alpha = static_cast<int32_t>(labels[px] == kLabelBackground ? p.alpha_bg_q12 : p.alpha_fg_q12);
      for (size_t c = 0; c < C; ++c) {
        const size_t i = px * C + c;
        uint32_t& mean = state[i * kBackgroundStateWords];
        uint32_t& var = state[i * kBackgroundStateWords + 1];
        const int32_t d = static_cast<int32_t>(uint32_t{image[i]} << 8) - static_cast<int32_t>(mean);
        const int32_t d4 = background_d4(image[i], mean);
        const int32_t s = std::min(d4 * d4, var_max);
        const int32_t v = static_cast<int32_t>(var);
        mean = static_cast<uint32_t>(static_cast<int32_t>(mean) + ((alpha * d + 2048) >> 12));
        var = static_cast<uint32_t>(std::clamp(v + ((alpha * (s - v) + 2048) >> 12), var_min, var_max));
      }
    }
  });
}

void background_initial_state(std::span<const uint8_t> image, size_t values, uint32_t var0_q8,
                              std::span<uint32_t> state) {
  require(image.size() >= values && state.size() >= values * kBackgroundStateWords,
          "background_initial_state: buffers smaller than the image");
  for (size_t i = 0; i < values; ++i) {
    state[i * kBackgroundStateWords] = uint32_t{image[i]} << 8;
    state[i * kBackgroundStateWords + 1] = var0_q8;
  }
}

}  // namespace vkp::cpu
