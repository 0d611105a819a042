#version 450
// Depth (metres) -> histogram bin, 4 pixels per invocation packed into one word (little-endian
// byte order, as the host reads a uint8 array). Same rule as kernels_cpu/depth_quantize.cpp:
// estimate the bin, then correct it against the host's edges, so the result is bit-exact.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint pixels;
  uint bins;
  float inv_bin_m;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Depth { float depth[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Bins { uint words[]; };
layout(std430, set = 0, binding = 2) readonly buffer Edges { float edges[]; };

const uint NO_BIN = 255u;

uint bin_of(float z) {
  if (!vkp_is_reading(z) || !(z >= edges[0]) || !(z < edges[pc.bins])) return NO_BIN;
  int last = int(pc.bins) - 1;
  int b = clamp(int((z - edges[0]) * pc.inv_bin_m), 0, last);
  while (b > 0 && z < edges[b]) --b;
  while (b < last && z >= edges[b + 1]) ++b;
  return uint(b);
}

void main() {
  uint w = VKP_INVOCATION;
  if (w >= pc.count) return;
  uint packed = 0u;
  for (uint k = 0u; k < 4u; ++k) {
    uint i = w * 4u + k;
    uint b = i < pc.pixels ? bin_of(depth[i]) : NO_BIN;
    packed |= b << (8u * k);
  }
  words[w] = packed;
}
