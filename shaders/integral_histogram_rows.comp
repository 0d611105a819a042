#version 450
// Pass 1 of 2: each invocation owns one (lattice row, bin) and writes that bin's running count
// along the row, over the band of pixel rows that ends at the lattice row. Neighbouring
// invocations own neighbouring bins, so each step of the column loop writes one contiguous run
// of `bins` words (bin-interleaved layout, engine/kernels/integral_histogram.h). At step 1 the
// band is the one pixel row above the lattice row.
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
layout(std430, set = 0, binding = 0) readonly buffer Bins { uint words[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Integral { uint cells[]; };

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint j = t / pc.bins;
  uint b = t % pc.bins;
  uint cols = lattice_cells(pc.width, pc.step);
  uint out_base = j * (cols + 1u) * pc.bins + b;
  cells[out_base] = 0u;
  if (j == 0u) {
    for (uint i = 1u; i <= cols; ++i) cells[out_base + i * pc.bins] = 0u;
    return;
  }
  uint y0 = lattice_pixel(j - 1u, pc.step, pc.height), y1 = lattice_pixel(j, pc.step, pc.height);
  uint run = 0u;
  for (uint i = 1u; i <= cols; ++i) {
    uint x0 = lattice_pixel(i - 1u, pc.step, pc.width), x1 = lattice_pixel(i, pc.step, pc.width);
    for (uint y = y0; y < y1; ++y)
      for (uint x = x0; x < x1; ++x) {
        uint k = y * pc.width + x;
        run += ((words[k >> 2u] >> ((k & 3u) * 8u)) & 0xffu) == b ? 1u : 0u;
      }
    cells[out_base + i * pc.bins] = run;
  }
}
