#version 450
// Seed 000's gradient planes, as kernels_cpu/edge_gradients.cpp: central differences with clamped
// coordinates, the magnitude floor(sqrt(Ii^2 + Ij^2)) in the vertical-edge plane where
// |Ij| <= |Ii| and in the horizontal-edge plane elsewhere, both 0 where a mask is used and the
// pixel's 3x3 neighbourhood holds no mask pixel. One invocation per output word (two pixels), so
// no two invocations write one word; integers throughout.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = output words = ceil(pixels / 2)
  uint width;
  uint height;
  uint use_mask;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Image { uint image[]; };
layout(std430, set = 0, binding = 1) readonly buffer Mask { uint mask[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Vertical { uint vertical[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Horizontal { uint horizontal[]; };

int pixel(uint x, uint y) {
  uint k = y * pc.width + x;
  return int((image[k >> 2u] >> ((k & 3u) * 8u)) & 0xffu);
}

bool near_mask(uint x, uint y) {
  if (pc.use_mask == 0u) return true;
  for (uint yy = y == 0u ? 0u : y - 1u; yy <= min(y + 1u, pc.height - 1u); ++yy)
    for (uint xx = x == 0u ? 0u : x - 1u; xx <= min(x + 1u, pc.width - 1u); ++xx) {
      uint k = yy * pc.width + xx;
      if (((mask[k >> 2u] >> ((k & 3u) * 8u)) & 0xffu) != 0u) return true;
    }
  return false;
}

uint integer_sqrt(uint v) {
  uint r = uint(sqrt(float(v)));
  while (r * r > v) --r;
  while ((r + 1u) * (r + 1u) <= v) ++r;
  return r;
}

// (vertical, horizontal) of pixel k.
uvec2 gradients(uint k) {
  uint x = k % pc.width, y = k / pc.width;
  int gi = pixel(min(x + 1u, pc.width - 1u), y) - pixel(x == 0u ? 0u : x - 1u, y);
  int gj = pixel(x, min(y + 1u, pc.height - 1u)) - pixel(x, y == 0u ? 0u : y - 1u);
  uint m = near_mask(x, y) ? integer_sqrt(uint(gi * gi + gj * gj)) : 0u;
  return abs(gj) <= abs(gi) ? uvec2(m, 0u) : uvec2(0u, m);
}

void main() {
  uint word = VKP_INVOCATION;
  if (word >= pc.count) return;
  uint pixels = pc.width * pc.height;
  uvec2 lo = gradients(2u * word);
  uvec2 hi = 2u * word + 1u < pixels ? gradients(2u * word + 1u) : uvec2(0u);
  vertical[word] = lo.x | (hi.x << 16);
  horizontal[word] = lo.y | (hi.y << 16);
}
