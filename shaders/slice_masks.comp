#version 450
// The masks of seed 003's histogram slices, as kernels_cpu/slice_masks.cpp: per pixel one word
// whose bit k is set when the pixel's code lies in slice k; code 0 in none. The host hands the
// word of every code (256 words, built from the slices as the CPU reference builds its table), so
// each invocation does one lookup.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = pixels
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Codes { uint words[]; };
layout(std430, set = 0, binding = 1) readonly buffer Table { uint word_of_code[256]; };
layout(std430, set = 0, binding = 2) writeonly buffer Masks { uint masks[]; };

void main() {
  uint i = VKP_INVOCATION;
  if (i >= pc.count) return;
  masks[i] = word_of_code[(words[i / 4u] >> (8u * (i % 4u))) & 0xffu];
}
