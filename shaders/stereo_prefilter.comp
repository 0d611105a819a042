#version 450
// OpenCV StereoBM's x-Sobel prefilter, capped: one invocation per 32-bit word (4 pixels), as
// kernels_cpu/stereo_prefilter.cpp defines it (coordinates clamped; padding bytes 0).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  int cap;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Image { uint image[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Filtered { uint filtered[]; };

int pixel(int x, int y) {
  uint i = uint(y) * pc.width + uint(x);
  return int((image[i >> 2] >> ((i & 3u) * 8u)) & 0xffu);
}

uint prefilter(uint i) {
  int w = int(pc.width), h = int(pc.height);
  int x = int(i % pc.width), y = int(i / pc.width);
  int ya = max(y - 1, 0), yb = min(y + 1, h - 1);
  int xl = max(x - 1, 0), xr = min(x + 1, w - 1);
  int sx = pixel(xr, ya) + 2 * pixel(xr, y) + pixel(xr, yb) - pixel(xl, ya) - 2 * pixel(xl, y) - pixel(xl, yb);
  return uint(clamp(sx, -pc.cap, pc.cap) + pc.cap);
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint pixels = pc.width * pc.height;
  uint word = 0u;
  for (uint b = 0u; b < 4u; ++b) {
    uint i = t * 4u + b;
    if (i < pixels) word |= prefilter(i) << (b * 8u);
  }
  filtered[t] = word;
}
