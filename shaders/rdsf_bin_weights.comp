#version 450
// The RDSF trainer's per-round weighted histograms (kernels_cpu/rdsf_bin_weights.cpp is the
// reference): one work group per pair; its invocations stride over the pair's codes a word at a
// time and add the samples' weights into a shared 256-counter histogram with atomics. Integer
// addition wraps and commutes, so the order the atomics land in does not change the sums.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER   // count = pairs x work-group size
  uint samples;
  uint row_words;   // row_bytes / 4
  uint slots;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Codes { uint codes[]; };     // uint8, 4 per word
layout(std430, set = 0, binding = 1) readonly buffer Weights { uint weights[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Sums { uint sums[]; };

shared uint hist[256];

void main() {
  uint idx = VKP_INVOCATION;
  // count is whole work groups, so a group returns here as one, before any barrier.
  if (idx >= pc.count) return;
  uint p = idx / gl_WorkGroupSize.x, lane = gl_LocalInvocationID.x;
  for (uint c = lane; c < 256u; c += gl_WorkGroupSize.x) hist[c] = 0u;
  barrier();
  uint words = (pc.samples + 3u) / 4u, row = p * pc.row_words;
  for (uint j = lane; j < words; j += gl_WorkGroupSize.x) {
    uint cw = codes[row + j];
    for (uint k = 0u; k < 4u; ++k) {
      uint i = 4u * j + k;
      if (i < pc.samples) atomicAdd(hist[(cw >> (8u * k)) & 0xffu], weights[i]);
    }
  }
  barrier();
  for (uint c = lane; c < pc.slots; c += gl_WorkGroupSize.x) sums[p * pc.slots + c] = hist[c];
}
