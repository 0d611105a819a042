#include "kernels_cpu/yd_histogram.h"

#include <algorithm>

#include "engine/core/error.h"

namespace vkp::cpu {

void yd_histogram(std::span<const uint16_t> disparity, const ImageShape& image, std::span<const int32_t> row_limits,
                  const YdPlaneShape& plane, std::span<uint32_t> histogram, ThreadPool* pool) {
  require(plane.columns == image.width, "yd_histogram: plane columns must equal the image width");
  require(disparity.size() >= image.pixels() && row_limits.size() >= static_cast<size_t>(plane.bins) &&
              histogram.size() >= plane.cells(),
          "yd_histogram: buffer too small");
  std::fill_n(histogram.begin(), plane.cells(), 0u);
  const size_t W = static_cast<size_t>(image.width);
  // Split over image columns: each column's cells are its own, whatever the bin.
  parallel_for(pool, W, rows_grain(image.height, 8192), [&](size_t c0, size_t c1) {
    for (int z = 0; z < image.height; ++z) {
      for (size_t y = c0; y < c1; ++y) {
        const uint16_t v = disparity[static_cast<size_t>(z) * W + y];
        if (v == 0) continue;
        const int b = plane.bin_of_value(v);
        if (b < plane.bins && z >= row_limits[b]) ++histogram[static_cast<size_t>(b) * W + y];
      }
    }
  });
}

}  // namespace vkp::cpu
