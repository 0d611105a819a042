#version 450
// The masks of seed 003's histogram slices, as kernels_cpu/slice_masks.cpp: per pixel one word
// whose bit k is set when the pixel's code lies in slice k (lo..hi inclusive); code 0 in none.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = pixels
  uint slices;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Codes { uint words[]; };
layout(std430, set = 0, binding = 1) readonly buffer Slices { uvec2 ranges[]; };  // (lo, hi)
layout(std430, set = 0, binding = 2) writeonly buffer Masks { uint masks[]; };

void main() {
  uint i = VKP_INVOCATION;
  if (i >= pc.count) return;
  uint code = (words[i / 4u] >> (8u * (i % 4u))) & 0xffu;
  uint word = 0u;
  if (code != 0u)
    for (uint k = 0u; k < pc.slices; ++k)
      if (code >= ranges[k].x && code <= ranges[k].y) word |= 1u << k;
  masks[i] = word;
}
