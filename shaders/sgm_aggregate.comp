#version 450
// One path direction of semi-global matching: one invocation per scanline of that direction,
// walking it pixel by pixel with the previous pixel's path costs in private memory, as
// kernels_cpu/sgm_aggregate.h defines them. The first direction writes the sum volume, the
// others add to it (every pixel lies on one scanline per direction: no two invocations share a
// word). Integer arithmetic throughout, so the sums equal the CPU's bit for bit.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const uint D = 64;  // disparities, a multiple of 4
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint p1;
  uint p2;
  int dx;
  int dy;
  uint accumulate;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Cost { uint cost[]; };  // uint8, 4 per word
layout(std430, set = 0, binding = 1) buffer Sum { uint sum[]; };             // uint16, 2 per word

const uint kNoPath = 0x3fffu;  // above any path cost, as on the CPU

ivec2 line_start(uint line) {
  int first_x = pc.dx >= 0 ? 0 : int(pc.width) - 1;
  int first_y = pc.dy >= 0 ? 0 : int(pc.height) - 1;
  if (pc.dy == 0) return ivec2(first_x, int(line));
  if (pc.dx == 0) return ivec2(int(line), first_y);
  if (line < pc.width) return ivec2(int(line), first_y);
  int j = int(line - pc.width);
  return ivec2(first_x, pc.dy > 0 ? j + 1 : j);
}

void main() {
  uint line = VKP_INVOCATION;
  if (line >= pc.count) return;
  uint prev[D];
  for (uint d = 0u; d < D; ++d) prev[d] = 0u;  // L = C at the first pixel
  uint prev_min = 0u;
  for (ivec2 q = line_start(line); q.x >= 0 && q.x < int(pc.width) && q.y >= 0 && q.y < int(pc.height);
       q += ivec2(pc.dx, pc.dy)) {
    uint at = (uint(q.y) * pc.width + uint(q.x)) * D;
    uint jump = prev_min + pc.p2;
    uint best = kNoPath;
    uint below = kNoPath;  // L(p-r, d-1) before it was overwritten
    for (uint d = 0u; d < D; d += 4u) {
      uint costs = cost[(at + d) >> 2];
      uint l[4];
      for (uint k = 0u; k < 4u; ++k) {
        uint dd = d + k;
        uint here = prev[dd];
        uint above = dd + 1u < D ? prev[dd + 1u] : kNoPath;
        uint near = min(here, min(below, above) + pc.p1);
        l[k] = ((costs >> (8u * k)) & 0xffu) + min(near, jump) - prev_min;
        below = here;
        prev[dd] = l[k];
        best = min(best, l[k]);
      }
      uint s = (at + d) >> 1;
      uint lo = l[0] | (l[1] << 16), hi = l[2] | (l[3] << 16);
      // No carries between halves: every half's sum stays below 2^15 (sgm_volumes.h).
      if (pc.accumulate != 0u) {
        lo += sum[s];
        hi += sum[s + 1u];
      }
      sum[s] = lo;
      sum[s + 1u] = hi;
    }
    prev_min = best;
  }
}
