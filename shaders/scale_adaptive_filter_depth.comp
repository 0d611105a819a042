#version 450
// Seed 002 eq. 14: Psi(y, b) = sum_o P(y, b + o) G_d,b(o), one invocation per plane cell, taps
// and weights from the table both backends read (engine/kernels/yd_plane_layout.h), summed in
// the CPU's order with no fused multiply-add (precise), as kernels_cpu/scale_adaptive_filter.cpp.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = columns * bins
  uint columns;
  uint bins;
  uint tap_words;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Histogram { uint histogram[]; };
layout(std430, set = 0, binding = 1) readonly buffer Taps { uint taps[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Psi { float psi[]; };

// A table word, or 0 past its end: the table is data, and reads must stay in bounds.
uint tap(uint i) { return i < pc.tap_words ? taps[i] : 0u; }

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  int b = int(t / pc.columns);
  uint y = t % pc.columns;
  uint h = uint(b) * 4u;
  int d_lo = int(tap(h)), d_hi = int(tap(h + 1u));
  uint start = tap(h + 3u);
  int first = max(d_lo, -b), last = min(d_hi, int(pc.bins) - 1 - b);
  precise float acc = 0.0;
  for (int o = first; o <= last; ++o) {
    precise float term = float(histogram[uint(b + o) * pc.columns + y]) * uintBitsToFloat(tap(start + uint(o) - uint(d_lo)));
    acc = acc + term;
  }
  psi[t] = acc;
}
