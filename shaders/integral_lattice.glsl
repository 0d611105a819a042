// The integral histogram's lattice (engine/kernels/integral_histogram.h, IntegralHistogramShape):
// every step-th pixel edge and the image's far edge.

// Lattice lines past the first along a side of `limit` pixels.
uint lattice_cells(uint limit, uint step) { return (limit + step - 1u) / step; }

// The pixel edge of lattice line i.
uint lattice_pixel(uint i, uint step, uint limit) { return min(i * step, limit); }

// The lattice line nearest to pixel edge x, clamped to the image, halves rounded up.
uint lattice_line(int x, uint step, uint limit) {
  if (x <= 0) return 0u;
  if (uint(x) >= limit) return lattice_cells(limit, step);
  return (uint(x) + step / 2u) / step;
}
