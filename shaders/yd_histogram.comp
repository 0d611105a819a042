#version 450
// The Y-D plane P(y, d) of seed 002 (eq. 8), as kernels_cpu/yd_histogram.cpp: one invocation per
// image column scans the column top to bottom and owns that column of the plane, so the counts
// need no atomics and are the CPU's bit for bit. Neighbouring invocations read neighbouring
// pixels of a row and, for equal bins, write neighbouring words.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = image width = plane columns
  uint height;
  uint bins;
  uint shift;      // log2(16 / bins per pixel)
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Disparity { uint disparity[]; };  // 2 x uint16 per word
layout(std430, set = 0, binding = 1) readonly buffer RowLimits { int row_limits[]; };
layout(std430, set = 0, binding = 2) buffer Histogram { uint histogram[]; };

uint value_at(uint pixel) {
  uint w = disparity[pixel >> 1];
  return (pixel & 1u) == 0u ? (w & 0xffffu) : (w >> 16);
}

void main() {
  uint y = VKP_INVOCATION;
  if (y >= pc.count) return;
  uint width = pc.count;
  for (uint b = 0u; b < pc.bins; ++b) histogram[b * width + y] = 0u;
  uint half_bin = (1u << pc.shift) >> 1;
  for (uint z = 0u; z < pc.height; ++z) {
    uint v = value_at(z * width + y);
    if (v == 0u) continue;
    uint b = (v + half_bin) >> pc.shift;
    if (b < pc.bins && int(z) >= row_limits[b]) histogram[b * width + y] += 1u;
  }
}
