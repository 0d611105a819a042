#version 450
// Census Hamming costs, four disparities (one word of the uint8 cost volume) per invocation,
// exactly as kernels_cpu/sgm_cost.h defines them: right column max(x - d, 0).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint disparities;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Left { uvec2 left[]; };
layout(std430, set = 0, binding = 1) readonly buffer Right { uvec2 right[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Cost { uint cost[]; };

void main() {
  uint w = VKP_INVOCATION;
  if (w >= pc.count) return;
  uint words_per_pixel = pc.disparities / 4u;
  uint p = w / words_per_pixel;
  uint d0 = (w % words_per_pixel) * 4u;
  uint x = p % pc.width;
  uint row = p - x;
  uvec2 l = left[p];
  uint packed = 0u;
  for (uint k = 0u; k < 4u; ++k) {
    uint d = d0 + k;
    uvec2 r = right[row + (d <= x ? x - d : 0u)];
    uvec2 diff = l ^ r;
    packed |= uint(bitCount(diff.x) + bitCount(diff.y)) << (8u * k);
  }
  cost[w] = packed;
}
