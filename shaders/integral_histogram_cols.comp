#version 450
// Pass 2 of 2: each invocation owns one (lattice column, bin) word position of a row and sums it
// down the lattice rows in place, turning row prefix counts into the integral. Invocation t touches word t
// of every row, so a work group reads and writes contiguous memory at every step.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "integral_lattice.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint bins;
  uint step;
} pc;
layout(std430, set = 0, binding = 0) buffer Integral { uint cells[]; };

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint row_words = (lattice_cells(pc.width, pc.step) + 1u) * pc.bins;
  uint acc = 0u;
  for (uint y = 1u; y <= lattice_cells(pc.height, pc.step); ++y) {
    uint i = y * row_words + t;
    acc += cells[i];
    cells[i] = acc;
  }
}
