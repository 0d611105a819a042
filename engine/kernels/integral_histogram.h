// Integral histograms (Porikli 2005) of quantised depth: one integral image per bin, so a
// rectangle's depth histogram costs 4 reads per bin whatever the rectangle's size.
//
// Layout (see docs/architecture.md for the measurements behind it): bin-interleaved, a lattice
// of cells of `bins` uint32 counts, row-major, with a zero first row and column so queries need
// no bounds branches. At `step` 1 the lattice is every pixel edge: (height+1) x (width+1) cells,
// cell (j, i) counting the pixels in [0,i) x [0,j). At step s the lattice keeps every s-th edge
// and the image's far edges: cell (j, i) counts [0, min(i·s, width)) x [0, min(j·s, height)),
// s² times less memory to write and to read, for rectangles whose edges are rounded to the
// lattice (lattice_x, lattice_y).
// Interleaving keeps the 4 corners' histograms contiguous: a query reads 4 runs of `bins`
// words instead of 4*bins scattered words. uint32 because a 640x480 frame holds 307200 pixels,
// past uint16's range, and a rectangle of a close window can hold more than 65535.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

namespace vkp {

// A half-open pixel rectangle [x0, x1) x [y0, y1).
struct PixelRect {
  int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int32_t area() const { return (x1 - x0) * (y1 - y0); }
};

struct IntegralHistogramShape {
  int width = 0;   // image width in pixels
  int height = 0;  // image height in pixels
  int bins = 0;
  int step = 1;    // lattice pitch in pixels, 1..kMaxStep

  static constexpr int kMaxStep = 8;

  int lattice_width() const { return (width + step - 1) / step; }    // lattice columns past the first
  int lattice_height() const { return (height + step - 1) / step; }  // lattice rows past the first
  size_t row_cells() const { return static_cast<size_t>(lattice_width()) + 1; }
  size_t cells() const { return row_cells() * (static_cast<size_t>(lattice_height()) + 1); }
  size_t words() const { return cells() * static_cast<size_t>(bins); }
  size_t bytes() const { return words() * sizeof(uint32_t); }
  // Lattice cell (i, j), i in [0, lattice_width()], j in [0, lattice_height()]: at step 1 the
  // pixel edge (x, y) itself.
  size_t cell_offset(int i, int j) const { return (static_cast<size_t>(j) * row_cells() + i) * bins; }
  // The lattice line nearest to pixel edge x (clamped to the image, halves rounded up); the far
  // edge of the image is a line of its own. The shaders round alike.
  int lattice_x(int x) const { return lattice_line(x, width); }
  int lattice_y(int y) const { return lattice_line(y, height); }
  // The pixel edge of lattice line i.
  int pixel_x(int i) const { return i * step < width ? i * step : width; }
  int pixel_y(int j) const { return j * step < height ? j * step : height; }
  // The rectangle with its edges moved to their lattice lines: the pixels a query of r counts.
  PixelRect on_lattice(const PixelRect& r) const {
    return {pixel_x(lattice_x(r.x0)), pixel_y(lattice_y(r.y0)), pixel_x(lattice_x(r.x1)), pixel_y(lattice_y(r.y1))};
  }
  bool contains(const PixelRect& r) const {
    return 0 <= r.x0 && r.x0 <= r.x1 && r.x1 <= width && 0 <= r.y0 && r.y0 <= r.y1 && r.y1 <= height;
  }

 private:
  int lattice_line(int x, int limit) const {
    if (x <= 0) return 0;
    if (x >= limit) return (limit + step - 1) / step;
    return (x + step / 2) / step;
  }
};

// A read-only view of an integral histogram in host memory.
class IntegralHistogramView {
 public:
  IntegralHistogramView(IntegralHistogramShape shape, std::span<const uint32_t> words);

  const IntegralHistogramShape& shape() const { return shape_; }
  // Writes the rectangle's count per bin into out (out.size() == bins), in O(bins).
  // Throws Error when the rectangle is not inside the image.
  void rect_counts(const PixelRect& rect, std::span<uint32_t> out) const;

 private:
  IntegralHistogramShape shape_;
  std::span<const uint32_t> words_;
};

}  // namespace vkp
