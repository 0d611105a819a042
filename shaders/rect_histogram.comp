#version 450
// Bin counts of many rectangles: one invocation per (rectangle, bin), 4 reads each. Rectangles
// are clipped to the image exactly as kernels_cpu/rect_histogram.cpp does, and their edges rounded
// to the integral's lattice.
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
layout(std430, set = 0, binding = 0) readonly buffer Integral { uint cells[]; };
layout(std430, set = 0, binding = 1) readonly buffer Rects { ivec4 rects[]; };  // x0 y0 x1 y1
layout(std430, set = 0, binding = 2) writeonly buffer Counts { uint counts[]; };

// The cell at pixel edge (x, y), rounded to the lattice.
uint cell(int x, int y, uint b) {
  uint i = lattice_line(x, pc.step, pc.width), j = lattice_line(y, pc.step, pc.height);
  return (j * (lattice_cells(pc.width, pc.step) + 1u) + i) * pc.bins + b;
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint r = t / pc.bins;
  uint b = t % pc.bins;
  ivec4 q = rects[r];
  int x0 = clamp(q.x, 0, int(pc.width));
  int y0 = clamp(q.y, 0, int(pc.height));
  int x1 = clamp(q.z, x0, int(pc.width));
  int y1 = clamp(q.w, y0, int(pc.height));
  counts[t] = cells[cell(x1, y1, b)] - cells[cell(x1, y0, b)] - cells[cell(x0, y1, b)] + cells[cell(x0, y0, b)];
}
