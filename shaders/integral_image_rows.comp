#version 450
// Pass 1 of 2 of the integral image (kernels_cpu/integral_image.cpp): invocation y writes row
// y + 1 as the running sum of image row y, and invocation `height` clears row 0. Pass 2 sums the
// columns down.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = height + 1
  uint width;
  uint height;
  uint bits;       // 8: one byte per pixel; 16: one uint16 per pixel
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Plane { uint plane[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Integral { uint integral[]; };

uint value(uint k) {
  if (pc.bits == 8u) return (plane[k >> 2u] >> ((k & 3u) * 8u)) & 0xffu;
  return (plane[k >> 1u] >> ((k & 1u) * 16u)) & 0xffffu;
}

void main() {
  uint y = VKP_INVOCATION;
  if (y >= pc.count) return;
  uint stride = pc.width + 1u;
  if (y == pc.height) {
    for (uint x = 0u; x < stride; ++x) integral[x] = 0u;
    return;
  }
  uint out_row = (y + 1u) * stride;
  integral[out_row] = 0u;
  uint run = 0u;
  for (uint x = 0u; x < pc.width; ++x) {
    run += value(y * pc.width + x);
    integral[out_row + x + 1u] = run;
  }
}
