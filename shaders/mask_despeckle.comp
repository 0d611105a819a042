#version 450
// Speck removal, exactly as kernels_cpu/mask_despeckle.cpp: a foreground pixel (byte 255) stays
// only with at least min_neighbours foreground pixels among its 8 neighbours inside the image.
// One invocation per output word (4 pixels).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint min_neighbours;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Src { uint src[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Dst { uint dst[]; };

bool is_set(uint x, uint y) {
  uint i = y * pc.width + x;
  return ((src[i >> 2u] >> ((i & 3u) * 8u)) & 0xffu) == 255u;
}

bool keep(uint x, uint y) {
  if (!is_set(x, y)) return false;
  uint y0 = y > 0u ? y - 1u : 0u, y1 = min(y + 1u, pc.height - 1u);
  uint x0 = x > 0u ? x - 1u : 0u, x1 = min(x + 1u, pc.width - 1u);
  uint n = 0u;
  for (uint ny = y0; ny <= y1; ++ny)
    for (uint nx = x0; nx <= x1; ++nx)
      if ((nx != x || ny != y) && is_set(nx, ny)) ++n;
  return n >= pc.min_neighbours;
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint pixels = pc.width * pc.height;
  uint word = 0u;
  for (uint j = 0u; j < 4u; ++j) {
    uint p = 4u * t + j;
    if (p >= pixels) break;
    if (keep(p % pc.width, p / pc.width)) word |= 255u << (8u * j);
  }
  dst[t] = word;
}
