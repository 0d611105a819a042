#version 450
// Block matching, as kernels_cpu/block_match.h defines it, bit for bit. A work group takes a
// tile of kTileW = 8 G columns x kTileH rows (G = min(4, work-group size), kTileH = min(size / G, 64))
// and, for kStep candidates d at a time, box-filters the tile's pixel costs in two sliding passes:
//  1. an invocation per column (the tile's plus the 2h-column rim) walks down the tile's rows,
//     adding the row that enters the window and subtracting the one that leaves, and writes the
//     column sums V(c, y) of each of the step's candidates into shared memory;
//  2. an invocation per 8-pixel run of one row slides along it: C(x) = C(x-1) + V(x+h) - V(x-h-1),
//     and folds C(x, d) into that pixel's winner-take-all state, kept in registers.
// So a pixel costs O(1) per candidate (about 2 pixel costs and 2 shared reads), whatever the
// window, and no per-pixel cost array is held. The state is what pick_disparity needs, built as
// d rises: the first least cost c0 at `best`, the costs at best-1 and best+1 (the parabola) and
// the least cost more than 1 px from best (uniqueness), which is the least of the costs before
// best-1 (a prefix minimum, taken when best is set) and of those after best+1 (since then).
// The texture sum (SAD) is one more box filter pass, of |ref - cap|, before d = 0.
// Foreground-only: a tile with no masked pixel writes zeros and leaves before any cost is
// computed, and a tile's candidates stop at its masked pixels' largest n, so the work follows
// the mask's area (person blobs are compact) and a mask made on the device is never read back.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
// The cost and the view are specialisation constants, not push constants: a driver that runs
// invocations as SIMD lanes (lavapipe) may evaluate both sides of a branch under masks, so a
// pipeline per case keeps the inner loops to one cost (measured: 816 -> 533 ms, d64 on lavapipe).
layout(constant_id = 1) const uint kCensus = 0u;     // 0: SAD of prefiltered bytes, 1: Hamming of census codes
layout(constant_id = 2) const uint kRightView = 0u;  // 1: the right view's map
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint max_disparity;
  uint block;
  uint uniqueness;    // percent
  uint texture_threshold;
  uint cap;
  uint subpixel;
  uint use_mask;
  uint tiles_x;       // tiles per row of tiles (host/vulkan_backend_stereo_bm.cpp: same geometry)
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Left { uint left[]; };
layout(std430, set = 0, binding = 1) readonly buffer Right { uint right[]; };
layout(std430, set = 0, binding = 2) readonly buffer Mask { uint mask[]; };
layout(std430, set = 0, binding = 3) coherent buffer Disparity { uint disparity[]; };

const uint kRun = 8u;            // pixels of one row per invocation in pass 2
const uint kMaxHalfBlock = 15u;  // kMaxBlock = 31 (engine/kernels/block_matching.h)
const uint kRuns = gl_WorkGroupSize.x < 4u ? gl_WorkGroupSize.x : 4u;  // runs per tile row
const uint kTileW = kRun * kRuns;
// At most 64 rows, which keeps vsum within 16 KiB (Vulkan's least maxComputeSharedMemorySize).
const uint kTileH = gl_WorkGroupSize.x / kRuns < 64u ? gl_WorkGroupSize.x / kRuns : 64u;
const uint kNone = 0xffffffffu;  // "no such cost yet"; window costs are < 2^16

// Candidates per pass (and per pair of barriers): 4 while their column sums fit in 16 KiB.
const uint kStep = kTileH <= 16u ? 4u : (kTileH <= 32u ? 2u : 1u);
const uint kPlane = kTileH * (kTileW + 2u * kMaxHalfBlock);
shared uint vsum[kStep * kPlane];  // V(c, y) of candidate d0 + i in plane i, row-major
shared uint any_foreground;
shared uint most_candidates;

uint byte_at_left(uint i) { return (left[i >> 2] >> ((i & 3u) * 8u)) & 0xffu; }
uint byte_at_right(uint i) { return (right[i >> 2] >> ((i & 3u) * 8u)) & 0xffu; }

// A pixel of the reference view (a) and of the other view (b): its prefiltered byte (SAD) or its
// two-word census code.
uvec2 ref_at(uint a) {
  if (kCensus == 0u) return uvec2(kRightView == 0u ? byte_at_left(a) : byte_at_right(a), 0u);
  return kRightView == 0u ? uvec2(left[2u * a], left[2u * a + 1u]) : uvec2(right[2u * a], right[2u * a + 1u]);
}
uvec2 other_at(uint b) {
  if (kCensus == 0u) return uvec2(kRightView == 0u ? byte_at_right(b) : byte_at_left(b), 0u);
  return kRightView == 0u ? uvec2(right[2u * b], right[2u * b + 1u]) : uvec2(left[2u * b], left[2u * b + 1u]);
}

// c(ref, other); d < 0 stands for the texture term |ref - cap| (SAD only).
uint pixel_cost(uvec2 r, uvec2 o, int d) {
  if (kCensus == 0u) return uint(abs(int(r.x) - int(d < 0 ? pc.cap : o.x)));
  return uint(bitCount(r.x ^ o.x) + bitCount(r.y ^ o.y));
}

bool wanted(int x, int y) {
  if (x >= int(pc.width) || y >= int(pc.height)) return false;
  uint p = uint(y) * pc.width + uint(x);
  return pc.use_mask == 0u || ((mask[p >> 2] >> ((p & 3u) * 8u)) & 0xffu) != 0u;
}

int candidates(int x) { return min(int(pc.max_disparity), kRightView == 0u ? x + 1 : int(pc.width) - x); }

// Pass 1 for candidates d0 .. d0 + kStep - 1: column sums of the tile's rows [y0, y0 + rows) into
// vsum, plane i for d0 + i. The reference pixel is read once for all kStep candidates.
void column_sums(int x0, int y0, int rows, int h, int d0) {
  int w = int(pc.width), hgt = int(pc.height), s = kRightView == 0u ? 1 : -1;
  uint stride = kTileW + uint(2 * h);
  for (uint c = gl_LocalInvocationID.x; c < stride; c += gl_WorkGroupSize.x) {
    int xc = x0 - h + int(c);
    uint xr = uint(clamp(xc, 0, w - 1));
    uint xo[kStep], v[kStep];
    for (uint i = 0u; i < kStep; ++i) {
      xo[i] = uint(clamp(xc - s * (d0 + int(i)), 0, w - 1));
      v[i] = 0u;
    }
    for (int j = -h; j <= h; ++j) {
      uint row = uint(clamp(y0 + j, 0, hgt - 1)) * pc.width;
      uvec2 r = ref_at(row + xr);
      for (uint i = 0u; i < kStep; ++i) v[i] += pixel_cost(r, other_at(row + xo[i]), d0 + int(i));
    }
    for (uint i = 0u; i < kStep; ++i) vsum[i * kPlane + c] = v[i];
    for (int y = 1; y < rows; ++y) {
      uint in_row = uint(min(y0 + y + h, hgt - 1)) * pc.width;
      uint out_row = uint(max(y0 + y - h - 1, 0)) * pc.width;
      uvec2 r_in = ref_at(in_row + xr), r_out = ref_at(out_row + xr);
      for (uint i = 0u; i < kStep; ++i) {
        int d = d0 + int(i);
        v[i] += pixel_cost(r_in, other_at(in_row + xo[i]), d);
        v[i] -= pixel_cost(r_out, other_at(out_row + xo[i]), d);
        vsum[i * kPlane + uint(y) * stride + c] = v[i];
      }
    }
  }
}

// Pass 2 for candidate d (-1: the texture sum): this invocation's 8 window costs, slid along the
// row from vsum, folded into each pixel's state.
void fold_candidate(int d, uint base, int h, int n[kRun], inout uint texture[kRun], inout uint c0[kRun],
                    inout uint best[kRun], inout uint cm[kRun], inout uint cp[kRun], inout uint prev[kRun],
                    inout uint before[kRun], inout uint left_min[kRun], inout uint right_min[kRun]) {
  uint sum = 0u;
  for (int j = 0; j < 2 * h; ++j) sum += vsum[base + uint(j)];
  [[unroll]] for (uint k = 0u; k < kRun; ++k) {
    sum += vsum[base + k + uint(2 * h)];
    if (k > 0u) sum -= vsum[base + k - 1u];
    if (d < 0) {
      texture[k] = sum;
    } else if (d < n[k]) {
      uint c = sum & 0xffffu;  // the CPU's uint16 costs (exact: they fit, block_matching.h)
      if (d == 0) {
        c0[k] = c;
        best[k] = 0u;
        cm[k] = 0u;
        cp[k] = 0u;
        prev[k] = c;
        before[k] = kNone;
        left_min[k] = kNone;
        right_min[k] = kNone;
      } else {
        uint ud = uint(d);
        if (c < c0[k]) {  // a new winner at d: best-1 = d-1, costs before it = before
          left_min[k] = before[k];
          cm[k] = prev[k];
          best[k] = ud;
          c0[k] = c;
          right_min[k] = kNone;
        } else if (ud == best[k] + 1u) {
          cp[k] = c;
        } else {
          right_min[k] = min(right_min[k], c);
        }
        before[k] = min(before[k], prev[k]);  // now the least cost at d' <= d-1
        prev[k] = c;
      }
    }
  }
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
  // Whole work groups exist or not (count is a multiple of the group size): barriers are safe.
  if (t >= pc.count) return;
  int x0 = int((group % pc.tiles_x) * kTileW), y0 = int((group / pc.tiles_x) * kTileH);
  // This invocation's run in pass 2 (lanes past kRuns * kTileH only help in pass 1).
  bool has_run = lane < kRuns * kTileH;
  int y = y0 + int(lane / kRuns), xa = x0 + int((lane % kRuns) * kRun);

  bool want[kRun];
  int n[kRun];
  int most = 0;
  [[unroll]] for (uint k = 0u; k < kRun; ++k) {
    want[k] = has_run && wanted(xa + int(k), y);
    n[k] = want[k] ? candidates(xa + int(k)) : 0;
    most = max(most, n[k]);
  }
  if (lane == 0u) {
    any_foreground = 0u;
    most_candidates = 0u;
  }
  barrier();
  if (most > 0) atomicMax(most_candidates, uint(most));
  barrier();
  int ds = int(most_candidates);
  if (ds == 0) {  // no foreground in the tile
    if (has_run && y < int(pc.height))
      [[unroll]] for (uint k = 0u; k < kRun; ++k)
        if (xa + int(k) < int(pc.width)) store(uint(y) * pc.width + uint(xa + int(k)), 0u);
    return;
  }

  int h = int(pc.block) / 2;
  int rows = min(int(kTileH), int(pc.height) - y0);
  uint stride = kTileW + uint(2 * h);
  uint base = (lane / kRuns) * stride + (lane % kRuns) * kRun;  // vsum index of column xa - h
  bool need_texture = kCensus == 0u && pc.texture_threshold > 0u;
  // Winner-take-all state per pixel (see the header).
  uint c0[kRun], best[kRun], cm[kRun], cp[kRun], prev[kRun], before[kRun], left_min[kRun], right_min[kRun];
  uint texture[kRun];
  [[unroll]] for (uint k = 0u; k < kRun; ++k) texture[k] = 0u;
  for (int d0 = need_texture ? -1 : 0; d0 < ds; d0 += int(kStep)) {
    barrier();  // pass 2 of the previous candidates has read vsum
    column_sums(x0, y0, rows, h, d0);
    barrier();
    if (has_run)
      for (uint i = 0u; i < kStep; ++i)
        fold_candidate(d0 + int(i), i * kPlane + base, h, n, texture, c0, best, cm, cp, prev, before, left_min,
                       right_min);
  }
  if (!has_run || y >= int(pc.height)) return;
  [[unroll]] for (uint k = 0u; k < kRun; ++k) {
    int x = xa + int(k);
    if (x >= int(pc.width)) continue;
    uint v = 0u;
    if (want[k] && !(need_texture && texture[k] < pc.texture_threshold)) {
      uint other = min(left_min[k], right_min[k]);
      bool unique = pc.uniqueness == 0u || other == kNone || other * 100u > c0[k] * (100u + pc.uniqueness);
      if (unique) {
        int b = int(best[k]), offset = 0;
        if (pc.subpixel != 0u && b > 0 && b < n[k] - 1) {
          int a = int(cm[k]) - int(cp[k]);
          int q = 2 * (int(cm[k]) + int(cp[k]) - 2 * int(c0[k]));
          if (q > 0) {
            int magnitude = int(uint(32 * abs(a) + q) / uint(2 * q));
            offset = a < 0 ? -magnitude : magnitude;
          }
        }
        v = uint(max(16 * b + offset, 1));
      }
    }
    store(uint(y) * pc.width + uint(x), v);
  }
}
