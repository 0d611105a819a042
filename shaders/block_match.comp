#version 450
// Block matching, as kernels_cpu/block_match.h defines it, bit for bit. A work group takes a
// segment of 2 x (work-group size) pixels of one row; for each candidate d it first sums the
// window's column of pixel costs for every column the segment needs (2 per invocation plus the
// 2h-column rim) into shared memory, then each invocation adds 2h+1 of them for each of its two
// pixels: about 2 (block + 1) pixel costs per pixel and candidate instead of block^2. The
// decision (winner, uniqueness, texture, sub-pixel) is pick_disparity's, line for line.
// Foreground-only: a work group whose pixels are all masked out writes zeros and leaves before
// any cost is computed, so the work follows the mask's area (person blobs are compact) and a
// mask made on the device never has to be read back or compacted.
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
  uint segments;      // segments of 2 x work-group size pixels per row
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Left { uint left[]; };
layout(std430, set = 0, binding = 1) readonly buffer Right { uint right[]; };
layout(std430, set = 0, binding = 2) readonly buffer Mask { uint mask[]; };
layout(std430, set = 0, binding = 3) coherent buffer Disparity { uint disparity[]; };

const int kMaxDisparities = 256;  // engine/stereo/block_matching.h
const int kMaxHalfBlock = 15;     // kMaxBlock = 31

shared uint columns[2 * gl_WorkGroupSize.x + 2 * kMaxHalfBlock];
shared uint any_foreground;
uint costs[2 * kMaxDisparities];  // this invocation's two pixels, interleaved: costs[2 d + i]

uint byte_at_left(uint i) { return (left[i >> 2] >> ((i & 3u) * 8u)) & 0xffu; }
uint byte_at_right(uint i) { return (right[i >> 2] >> ((i & 3u) * 8u)) & 0xffu; }
uint ref_byte(uint a) { return pc.right_view == 0u ? byte_at_left(a) : byte_at_right(a); }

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

bool wanted(int x, int y) {
  if (x >= int(pc.width)) return false;
  uint p = uint(y) * pc.width + uint(x);
  return pc.use_mask == 0u || ((mask[p >> 2] >> ((p & 3u) * 8u)) & 0xffu) != 0u;
}

int candidates(int x) { return min(int(pc.max_disparity), pc.right_view == 0u ? x + 1 : int(pc.width) - x); }

uint window_texture(int x, int y, int h) {
  uint t = 0u;
  for (int j = -h; j <= h; ++j)
    for (int k = -h; k <= h; ++k) {
      uint a = uint(clamp(y + j, 0, int(pc.height) - 1)) * pc.width + uint(clamp(x + k, 0, int(pc.width) - 1));
      t += uint(abs(int(ref_byte(a)) - int(pc.cap)));
    }
  return t;
}

// pick_disparity of kernels_cpu/block_match.cpp over costs[2 d + i], d < n.
uint decide(uint i, int n, uint texture) {
  int best = 0;
  for (int d = 1; d < n; ++d)
    if (costs[2 * d + int(i)] < costs[2 * best + int(i)]) best = d;
  if (pc.census == 0u && texture < pc.texture_threshold) return 0u;
  uint c0 = costs[2 * best + int(i)];
  if (pc.uniqueness > 0u) {
    uint limit = c0 * (100u + pc.uniqueness);
    for (int d = 0; d < n; ++d)
      if (abs(d - best) > 1 && costs[2 * d + int(i)] * 100u <= limit) return 0u;
  }
  int offset = 0;
  if (pc.subpixel != 0u && best > 0 && best < n - 1) {
    int cm = int(costs[2 * (best - 1) + int(i)]), cp = int(costs[2 * (best + 1) + int(i)]);
    int a = cm - cp;
    int q = 2 * (cm + cp - 2 * int(c0));
    if (q > 0) {
      int magnitude = int(uint(32 * abs(a) + q) / uint(2 * q));
      offset = a < 0 ? -magnitude : magnitude;
    }
  }
  return uint(max(16 * best + offset, 1));
}

// Writes one pixel's 16 bits; the other half of the word belongs to another invocation (or, past
// the last pixel, is padding and written 0), so both halves are set with atomics.
void store(uint p, uint v) {
  uint shift = (p & 1u) * 16u;
  atomicAnd(disparity[p >> 1], ~(0xffffu << shift));
  atomicOr(disparity[p >> 1], v << shift);
  if (p + 1u == pc.width * pc.height && (p & 1u) == 0u) atomicAnd(disparity[p >> 1], 0xffffu);
}

void main() {
  uint t = VKP_INVOCATION;
  uint lane = gl_LocalInvocationID.x;
  uint group = t / gl_WorkGroupSize.x;
  uint span = 2u * gl_WorkGroupSize.x;
  // Whole work groups exist or not (count is a multiple of the group size): barriers are safe.
  if (t >= pc.count) return;
  int y = int(group / pc.segments);
  int x0 = int((group % pc.segments) * span);
  int xa = x0 + 2 * int(lane);
  bool want[2] = bool[2](wanted(xa, y), wanted(xa + 1, y));

  if (lane == 0u) any_foreground = 0u;
  barrier();
  if (want[0] || want[1]) atomicOr(any_foreground, 1u);
  barrier();
  if (any_foreground == 0u) {
    for (int i = 0; i < 2; ++i)
      if (xa + i < int(pc.width)) store(uint(y) * pc.width + uint(xa + i), 0u);
    return;
  }

  int w = int(pc.width), hgt = int(pc.height), h = int(pc.block) / 2;
  int s = pc.right_view == 0u ? 1 : -1;
  int n[2] = int[2](want[0] ? candidates(xa) : 0, want[1] ? candidates(xa + 1) : 0);
  uint needed = span + uint(2 * h);
  for (int d = 0; d < int(pc.max_disparity); ++d) {
    barrier();  // the previous candidate's columns have been read
    for (uint c = lane; c < needed; c += gl_WorkGroupSize.x) {
      int xc = x0 - h + int(c);
      uint xr = uint(clamp(xc, 0, w - 1)), xo = uint(clamp(xc - s * d, 0, w - 1));
      uint sum = 0u;
      for (int j = -h; j <= h; ++j) {
        uint row = uint(clamp(y + j, 0, hgt - 1)) * pc.width;
        sum += pixel_cost(row + xr, row + xo);
      }
      columns[c] = sum;
    }
    barrier();
    if (d < max(n[0], n[1])) {
      uint first = 0u;
      for (int k = 0; k <= 2 * h; ++k) first += columns[2u * lane + uint(k)];
      costs[2 * d] = first;
      costs[2 * d + 1] = first - columns[2u * lane] + columns[2u * lane + uint(2 * h + 1)];
    }
  }
  for (int i = 0; i < 2; ++i) {
    if (xa + i >= w) continue;
    uint texture = pc.census == 0u && pc.texture_threshold > 0u ? window_texture(xa + i, y, h) : 0u;
    store(uint(y) * pc.width + uint(xa + i), want[i] ? decide(uint(i), n[i], texture) : 0u);
  }
}
