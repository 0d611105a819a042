#version 450
// The thermal filter bank (kernels_cpu/thermal_filter.cpp): one invocation per pixel, the max
// over the bank of each clipped Gaussian of the pixel's value, 0 outside every filter.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = pixels
  uint filters;
} pc;
struct Filter {
  float mean;
  float spread;
  float low;
  float high;
};
layout(std430, set = 0, binding = 0) readonly buffer Image { uint image[]; };
layout(std430, set = 0, binding = 1) readonly buffer Bank { Filter bank[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Response { float response[]; };

void main() {
  uint i = VKP_INVOCATION;
  if (i >= pc.count) return;
  float v = float((image[i >> 1u] >> ((i & 1u) * 16u)) & 0xffffu);
  float best = 0.0;
  for (uint k = 0u; k < pc.filters; ++k) {
    Filter f = bank[k];
    float d = v - f.mean;
    if (abs(d) < f.spread) best = max(best, (f.high - f.low) * exp(-(d * d) / (f.spread * f.spread)) + f.low);
  }
  response[i] = best;
}
