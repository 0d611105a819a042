#version 450
// Pass 2 of 2 of the integral image (kernels_cpu/integral_image.cpp): invocation x adds each
// row's word of column x to the one below it, top to bottom.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = width + 1
  uint height;
} pc;
layout(std430, set = 0, binding = 0) buffer Integral { uint integral[]; };

void main() {
  uint x = VKP_INVOCATION;
  if (x >= pc.count) return;
  uint stride = pc.count;
  for (uint y = 1u; y <= pc.height; ++y) integral[y * stride + x] += integral[(y - 1u) * stride + x];
}
