#version 450
// Floor removal before the Y-D plane, one invocation per word (two pixels) of the disparity map,
// as kernels_cpu/disparity_floor_cut.h defines it: keep v when 16 f B g(x, y) >= (h_min - d) v,
// with g = (gx x + gy y) + g0. Only correctly rounded multiplies and adds, marked precise, so the
// CPU's float result is reproduced bit for bit.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  float gx;
  float gy;
  float g0;
  float fx_baseline_16;
  float height_rhs;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Disparity { uint disparity[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Out { uint result[]; };

uint cut(uint p, uint v) {
  if (v == 0u) return 0u;
  precise float gx = pc.gx * float(p % pc.width);
  precise float gy = pc.gy * float(p / pc.width);
  precise float g = (gx + gy) + pc.g0;
  precise float lhs = pc.fx_baseline_16 * g;
  precise float rhs = pc.height_rhs * float(v);
  return lhs >= rhs ? v : 0u;
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint pixels = pc.width * pc.height;
  uint word = disparity[t];
  uint lo = cut(2u * t, word & 0xffffu);
  uint hi = 2u * t + 1u < pixels ? cut(2u * t + 1u, word >> 16) : 0u;
  result[t] = lo | (hi << 16);
}
