#version 450
// Left-right consistency, one invocation per word (two pixels) of the left map, as
// kernels_cpu/disparity_lr_check.h defines it.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  int max_diff16;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Left { uint left[]; };
layout(std430, set = 0, binding = 1) readonly buffer Right { uint right[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Out { uint result[]; };

int right_at(uint i) { return int((right[i >> 1] >> ((i & 1u) * 16u)) & 0xffffu); }

uint check(uint p, int v) {
  int x = int(p % pc.width);
  int xr = x - (v + 8) / 16;
  if (v == 0 || xr < 0) return 0u;
  int r = right_at(p - uint(x) + uint(xr));
  return (r != 0 && abs(v - r) <= pc.max_diff16) ? uint(v) : 0u;
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint pixels = pc.width * pc.height;
  uint word = left[t];
  uint lo = check(2u * t, int(word & 0xffffu));
  uint hi = 2u * t + 1u < pixels ? check(2u * t + 1u, int(word >> 16)) : 0u;
  result[t] = lo | (hi << 16);
}
