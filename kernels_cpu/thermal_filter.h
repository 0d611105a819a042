// The thermal filter bank of seed 002 (eq. 44): each pixel's value through every clipped Gaussian
// of the bank, the largest output kept. A pixel outside every filter's range gives 0.
#pragma once
#include <cmath>
#include <cstdint>
#include <span>

#include "engine/kernels/thermal_layout.h"
#include "kernels_cpu/thread_pool.h"

namespace vkp::cpu {

// One filter's output for value v; the float arithmetic is the shader's, step by step.
inline float thermal_filter_value(const ThermalFilter& f, float v) {
  const float d = v - f.mean;
  if (!(std::fabs(d) < f.spread)) return 0.0f;
  return (f.high - f.low) * std::exp(-(d * d) / (f.spread * f.spread)) + f.low;
}

// response[i] = max(0, max over the bank of thermal_filter_value(bank[k], image[i])).
void thermal_filter(std::span<const uint16_t> image, std::span<const ThermalFilter> bank,
                    const ThermalFilterParams& p, std::span<float> response, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
