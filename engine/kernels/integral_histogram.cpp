#include "engine/kernels/integral_histogram.h"

#include <string>

#include "engine/core/error.h"

namespace vkp {

IntegralHistogramView::IntegralHistogramView(IntegralHistogramShape shape, std::span<const uint32_t> words)
    : shape_(shape), words_(words) {
  require(words.size() == shape.words(), "integral histogram view: expected " + std::to_string(shape.words()) +
                                             " words, got " + std::to_string(words.size()));
}

void IntegralHistogramView::rect_counts(const PixelRect& r, std::span<uint32_t> out) const {
  // Hot path: build the message only on failure.
  if (!shape_.contains(r))
    throw Error("rectangle [" + std::to_string(r.x0) + "," + std::to_string(r.x1) + ")x[" +
                                  std::to_string(r.y0) + "," + std::to_string(r.y1) + ") is outside the " +
                                  std::to_string(shape_.width) + "x" + std::to_string(shape_.height) + " image");
  if (out.size() != static_cast<size_t>(shape_.bins)) throw Error("rect_counts: output must hold one count per bin");
  const int i0 = shape_.lattice_x(r.x0), i1 = shape_.lattice_x(r.x1);
  const int j0 = shape_.lattice_y(r.y0), j1 = shape_.lattice_y(r.y1);
  const uint32_t* a = &words_[shape_.cell_offset(i0, j0)];
  const uint32_t* b = &words_[shape_.cell_offset(i1, j0)];
  const uint32_t* c = &words_[shape_.cell_offset(i0, j1)];
  const uint32_t* d = &words_[shape_.cell_offset(i1, j1)];
  // Unsigned wrap-around makes d - b - c + a exact even when intermediate values wrap.
  for (int i = 0; i < shape_.bins; ++i) out[i] = d[i] - b[i] - c[i] + a[i];
}

}  // namespace vkp
