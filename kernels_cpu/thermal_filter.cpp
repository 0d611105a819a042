#include "kernels_cpu/thermal_filter.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace vkp::cpu {

void thermal_filter(std::span<const uint16_t> image, std::span<const ThermalFilter> bank,
                    const ThermalFilterParams& p, std::span<float> response, ThreadPool* pool) {
  const size_t n = p.image.pixels();
  require(image.size() >= n && response.size() >= n && bank.size() >= static_cast<size_t>(p.filters),
          "thermal_filter: buffer too small");
  parallel_for(pool, n, 4096, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      float best = 0.0f;
      for (int k = 0; k < p.filters; ++k) best = std::max(best, thermal_filter_value(bank[k], image[i]));
      response[i] = best;
    }
  });
}

}  // namespace vkp::cpu
