#version 450
// One pass of binary erosion/dilation of the foreground pixels (byte 255) along the rows or the
// columns, window clipped to the image, exactly as kernels_cpu/mask_morphology.cpp: one
// invocation per output word.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint dilate;  // 0 = erode, 1 = dilate
  uint radius;
  uint columns;  // 0 = along the rows, 1 = along the columns
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Src { uint src[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Dst { uint dst[]; };

bool is_set(uint i) { return ((src[i >> 2u] >> ((i & 3u) * 8u)) & 0xffu) == 255u; }

bool window(uint x, uint y) {
  bool erode = pc.dilate == 0u;
  uint rx = pc.columns == 0u ? pc.radius : 0u, ry = pc.columns == 1u ? pc.radius : 0u;
  uint y0 = y > ry ? y - ry : 0u, y1 = min(y + ry, pc.height - 1u);
  uint x0 = x > rx ? x - rx : 0u, x1 = min(x + rx, pc.width - 1u);
  for (uint ny = y0; ny <= y1; ++ny)
    for (uint nx = x0; nx <= x1; ++nx)
      if (is_set(ny * pc.width + nx) != erode) return !erode;
  return erode;
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint pixels = pc.width * pc.height;
  uint word = 0u;
  for (uint j = 0u; j < 4u; ++j) {
    uint p = 4u * t + j;
    if (p >= pixels) break;
    if (window(p % pc.width, p / pc.width)) word |= 255u << (8u * j);
  }
  dst[t] = word;
}
