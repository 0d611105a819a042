// Integral histograms (Porikli 2005) of quantised depth: one integral image per bin, so a
// rectangle's depth histogram costs 4 reads per bin whatever the rectangle's size.
//
// Layout (see docs/architecture.md for the measurements behind it): bin-interleaved,
// (height+1) x (width+1) cells of `bins` uint32 counts, row-major, with a zero first row and
// column so queries need no bounds branches. Cell (y, x) counts the pixels in [0,x) x [0,y).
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

  size_t row_cells() const { return static_cast<size_t>(width) + 1; }
  size_t cells() const { return row_cells() * (static_cast<size_t>(height) + 1); }
  size_t words() const { return cells() * static_cast<size_t>(bins); }
  size_t bytes() const { return words() * sizeof(uint32_t); }
  size_t cell_offset(int x, int y) const { return (static_cast<size_t>(y) * row_cells() + x) * bins; }
  bool contains(const PixelRect& r) const {
    return 0 <= r.x0 && r.x0 <= r.x1 && r.x1 <= width && 0 <= r.y0 && r.y0 <= r.y1 && r.y1 <= height;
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
