#version 450
// Pass 1 of 2: each invocation owns one (row, bin) and writes that bin's running count along
// the row. Neighbouring invocations own neighbouring bins, so each step of the row loop writes
// one contiguous run of `bins` words (bin-interleaved layout, engine/kernels/integral_histogram.h).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint bins;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Bins { uint words[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Integral { uint cells[]; };

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint y = t / pc.bins;
  uint b = t % pc.bins;
  uint out_base = y * (pc.width + 1u) * pc.bins + b;
  cells[out_base] = 0u;
  if (y == 0u) {
    for (uint x = 1u; x <= pc.width; ++x) cells[out_base + x * pc.bins] = 0u;
    return;
  }
  uint src = (y - 1u) * pc.width;
  uint run = 0u;
  for (uint x = 0u; x < pc.width; ++x) {
    uint i = src + x;
    uint v = (words[i >> 2u] >> ((i & 3u) * 8u)) & 0xffu;
    run += v == b ? 1u : 0u;
    cells[out_base + (x + 1u) * pc.bins] = run;
  }
}
