#version 450
// Block matching, one invocation per output word (two pixels): every candidate's window cost
// summed directly, then the decision of kernels_cpu/block_match.h pick_disparity, in the same
// integers, so the result equals the CPU's bit for bit. Masked-out pixels return before any
// cost is computed, so a foreground mask cuts the work to its area (work groups of background
// words finish at once; a mask from the background model never leaves the device).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint max_disparity;
  uint block;
  uint census;        // 0: SAD of prefiltered bytes, 1: Hamming of two-word census codes
  uint uniqueness;    // percent
  uint texture_threshold;
  uint cap;
  uint subpixel;
  uint right_view;
  uint use_mask;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Left { uint left[]; };
layout(std430, set = 0, binding = 1) readonly buffer Right { uint right[]; };
layout(std430, set = 0, binding = 2) readonly buffer Mask { uint mask[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Disparity { uint disparity[]; };

const int kMaxDisparities = 256;  // engine/stereo/block_matching.h

uint byte_at_left(uint i) { return (left[i >> 2] >> ((i & 3u) * 8u)) & 0xffu; }
uint byte_at_right(uint i) { return (right[i >> 2] >> ((i & 3u) * 8u)) & 0xffu; }

// c(ref(a), other(b)) for pixel indices a (reference view) and b (other view).
uint pixel_cost(uint a, uint b) {
  bool left_ref = pc.right_view == 0u;
  if (pc.census == 0u) {
    int va = int(left_ref ? byte_at_left(a) : byte_at_right(a));
    int vb = int(left_ref ? byte_at_right(b) : byte_at_left(b));
    return uint(abs(va - vb));
  }
  uvec2 ca = left_ref ? uvec2(left[2u * a], left[2u * a + 1u]) : uvec2(right[2u * a], right[2u * a + 1u]);
  uvec2 cb = left_ref ? uvec2(right[2u * b], right[2u * b + 1u]) : uvec2(left[2u * b], left[2u * b + 1u]);
  return uint(bitCount(ca.x ^ cb.x) + bitCount(ca.y ^ cb.y));
}

uint ref_byte(uint a) { return pc.right_view == 0u ? byte_at_left(a) : byte_at_right(a); }

uint match_pixel(uint p) {
  if (pc.use_mask != 0u && ((mask[p >> 2] >> ((p & 3u) * 8u)) & 0xffu) == 0u) return 0u;
  int w = int(pc.width), hgt = int(pc.height), h = int(pc.block) / 2;
  int x = int(p % pc.width), y = int(p / pc.width);
  int s = pc.right_view == 0u ? 1 : -1;
  int n = min(int(pc.max_disparity), pc.right_view == 0u ? x + 1 : w - x);
  uint cost[kMaxDisparities];
  uint texture = 0u;
  int best = 0;
  for (int d = 0; d < n; ++d) {
    uint sum = 0u;
    for (int j = -h; j <= h; ++j) {
      uint row = uint(clamp(y + j, 0, hgt - 1)) * pc.width;
      for (int k = -h; k <= h; ++k) {
        uint xa = uint(clamp(x + k, 0, w - 1));
        sum += pixel_cost(row + xa, row + uint(clamp(x + k - s * d, 0, w - 1)));
        if (pc.census == 0u && d == 0) texture += uint(abs(int(ref_byte(row + xa)) - int(pc.cap)));
      }
    }
    cost[d] = sum;
    if (sum < cost[best]) best = d;
  }
  if (pc.census == 0u && texture < pc.texture_threshold) return 0u;
  uint c0 = cost[best];
  if (pc.uniqueness > 0u) {
    uint limit = c0 * (100u + pc.uniqueness);
    for (int d = 0; d < n; ++d)
      if (abs(d - best) > 1 && cost[d] * 100u <= limit) return 0u;
  }
  int offset = 0;
  if (pc.subpixel != 0u && best > 0 && best < n - 1) {
    int a = int(cost[best - 1]) - int(cost[best + 1]);
    int q = 2 * (int(cost[best - 1]) + int(cost[best + 1]) - 2 * int(c0));
    if (q > 0) {
      int magnitude = int(uint(32 * abs(a) + q) / uint(2 * q));
      offset = a < 0 ? -magnitude : magnitude;
    }
  }
  return uint(max(16 * best + offset, 1));
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint pixels = pc.width * pc.height;
  uint lo = match_pixel(2u * t);
  uint hi = 2u * t + 1u < pixels ? match_pixel(2u * t + 1u) : 0u;
  disparity[t] = lo | (hi << 16);
}
