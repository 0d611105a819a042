#version 450
// Seed 002 eq. 16: Psi^(y, b) = sum_u Psi(y + u, b) G_y,b(u), u in [-w_gamma, w_gamma], one
// invocation per plane cell, weights from the shared table, CPU order, no fused multiply-add,
// as kernels_cpu/scale_adaptive_filter.cpp.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = columns * bins
  uint columns;
  uint bins;
  uint tap_words;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Psi { float psi[]; };
layout(std430, set = 0, binding = 1) readonly buffer Taps { uint taps[]; };
layout(std430, set = 0, binding = 2) writeonly buffer PsiHat { float psi_hat[]; };

uint tap(uint i) { return i < pc.tap_words ? taps[i] : 0u; }

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint b = t / pc.columns;
  int y = int(t % pc.columns);
  uint h = b * 4u;
  uint d_lo = tap(h), d_hi = tap(h + 1u), start = tap(h + 3u) + d_hi - d_lo + 1u;
  int y_half = int(tap(h + 2u));
  // A negative y_half (a corrupt table) gives no taps, as on the CPU.
  int first = y_half < 0 ? 0 : max(-y_half, -y);
  int last = min(y_half, int(pc.columns) - 1 - y);
  uint row = b * pc.columns;
  precise float acc = 0.0;
  for (int u = first; u <= last; ++u) {
    precise float term = psi[row + uint(y + u)] * uintBitsToFloat(tap(start + uint(u) + uint(y_half)));
    acc = acc + term;
  }
  psi_hat[t] = acc;
}
