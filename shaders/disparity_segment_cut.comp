#version 450
// Seed 002's segment cut-out (eqs. 29-30) for all of a frame's segments, one invocation per word
// (two pixels), as kernels_cpu/disparity_segment_cut.h defines it: a pixel takes the first
// segment whose columns and value range hold it (label k + 1) and leaves the rest map.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint segments;
} pc;
struct SegmentBox {
  int col_lo;
  int col_hi;
  int value_lo;
  int value_hi;
};
layout(std430, set = 0, binding = 0) readonly buffer Disparity { uint disparity[]; };
layout(std430, set = 0, binding = 1) readonly buffer Segments { SegmentBox boxes[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Labels { uint labels[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Rest { uint rest[]; };

// 1 + the first segment holding the pixel, 0 for none.
uint label_of(uint p, uint v) {
  if (v == 0u) return 0u;
  int x = int(p % pc.width);
  int value = int(v);
  for (uint k = 0u; k < pc.segments; ++k) {
    SegmentBox s = boxes[k];
    if (x >= s.col_lo && x <= s.col_hi && value >= s.value_lo && value <= s.value_hi) return k + 1u;
  }
  return 0u;
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint pixels = pc.width * pc.height;
  uint word = disparity[t];
  uint v0 = word & 0xffffu, v1 = word >> 16;
  bool has_hi = 2u * t + 1u < pixels;
  uint l0 = label_of(2u * t, v0);
  uint l1 = has_hi ? label_of(2u * t + 1u, v1) : 0u;
  uint r0 = l0 == 0u ? v0 : 0u;
  uint r1 = has_hi && l1 == 0u ? v1 : 0u;
  labels[t] = l0 | (l1 << 16);
  rest[t] = r0 | (r1 << 16);
}
