#version 450
// The histogram of seed 003's depth codes, as kernels_cpu/slice_histogram.cpp: each invocation
// reads one word (4 codes) and counts them in its work group's shared bins, which the group then
// adds to the global bins. Integer atomics commute, so the counts are the CPU's.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = words of the code image
  uint pixels;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Codes { uint words[]; };
layout(std430, set = 0, binding = 1) buffer Histogram { uint histogram[]; };

shared uint bins[256];

void main() {
  for (uint b = gl_LocalInvocationID.x; b < 256u; b += gl_WorkGroupSize.x) bins[b] = 0u;
  barrier();
  uint w = VKP_INVOCATION;
  // No early return: every invocation of the group must reach the barriers.
  if (w < pc.count) {
    uint packed = words[w];
    for (uint k = 0u; k < 4u; ++k)
      if (w * 4u + k < pc.pixels) atomicAdd(bins[(packed >> (8u * k)) & 0xffu], 1u);
  }
  barrier();
  for (uint b = gl_LocalInvocationID.x; b < 256u; b += gl_WorkGroupSize.x)
    if (bins[b] != 0u) atomicAdd(histogram[b], bins[b]);
}
