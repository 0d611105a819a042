#version 450
// 9x7 census code of one pixel per invocation, exactly as kernels_cpu/census_transform.h
// defines it: bit k = k-th neighbour (row-major, centre skipped) darker than the centre,
// coordinates clamped to the image.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Image { uint image[]; };  // 4 pixels per word
layout(std430, set = 0, binding = 1) writeonly buffer Codes { uvec2 codes[]; };

uint gray(int x, int y) {
  uint p = uint(clamp(y, 0, int(pc.height) - 1)) * pc.width + uint(clamp(x, 0, int(pc.width) - 1));
  return (image[p >> 2] >> ((p & 3u) * 8u)) & 0xffu;
}

void main() {
  uint p = VKP_INVOCATION;
  if (p >= pc.count) return;
  int x = int(p % pc.width);
  int y = int(p / pc.width);
  uint centre = gray(x, y);
  uvec2 code = uvec2(0u);
  uint bit = 0u;
  for (int dy = -3; dy <= 3; ++dy) {
    for (int dx = -4; dx <= 4; ++dx) {
      if (dy == 0 && dx == 0) continue;
      uint darker = gray(x + dx, y + dy) < centre ? 1u : 0u;
      if (bit < 32u) code.x |= darker << bit; else code.y |= darker << (bit - 32u);
      ++bit;
    }
  }
  codes[p] = code;
}
