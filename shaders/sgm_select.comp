#version 450
// Winner takes all over the sum volume, two pixels (one word of a uint16 map) per invocation:
// invocations [0, words) write the left view's map, [words, 2 words) the right view's, exactly
// as kernels_cpu/sgm_select.h defines them (uniqueness, integer sub-pixel parabola).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint disparities;
  uint uniqueness;
  uint words;  // words of one disparity map
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Sum { uint sum[]; };  // uint16, 2 per word
layout(std430, set = 0, binding = 1) writeonly buffer Left { uint left_map[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Right { uint right_map[]; };

uint sum_at(uint pixel, uint d) {
  uint i = pixel * pc.disparities + d;
  return (sum[i >> 1] >> ((i & 1u) * 16u)) & 0xffffu;
}

uint left_disparity(uint p) {
  uint D = pc.disparities;
  uint best = 0u, least = sum_at(p, 0u);
  for (uint d = 1u; d < D; ++d) {
    uint v = sum_at(p, d);
    if (v < least) {
      least = v;
      best = d;
    }
  }
  for (uint d = 0u; d < D; ++d)
    if ((d > best + 1u || d + 1u < best) && sum_at(p, d) * (100u - pc.uniqueness) < least * 100u) return 0u;
  int off = 0;
  if (best > 0u && best < D - 1u) {
    int below = int(sum_at(p, best - 1u)), above = int(sum_at(p, best + 1u));
    int q = max(below + above - 2 * int(least), 1);
    int n = 16 * (below - above);
    off = (abs(n) + q) / (2 * q) * (n < 0 ? -1 : 1);  // non-negative division only
  }
  return uint(int(best) * 16 + off);
}

uint right_disparity(uint p) {
  uint x = p % pc.width;
  uint last = min(pc.disparities - 1u, pc.width - 1u - x);
  uint best = 0u, least = sum_at(p, 0u);
  for (uint d = 1u; d <= last; ++d) {
    uint v = sum_at(p + d, d);
    if (v < least) {
      least = v;
      best = d;
    }
  }
  return best * 16u;
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  bool right = t >= pc.words;
  uint w = right ? t - pc.words : t;
  uint pixels = pc.width * pc.height;
  uint packed = 0u;
  for (uint i = 0u; i < 2u; ++i) {
    uint p = 2u * w + i;
    if (p < pixels) packed |= (right ? right_disparity(p) : left_disparity(p)) << (16u * i);
  }
  if (right) right_map[w] = packed; else left_map[w] = packed;
}
