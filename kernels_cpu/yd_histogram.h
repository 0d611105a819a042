// The Y-D plane of seed 002 (eq. 8): for each image column y and disparity bin b, the number of
// pixels of that column whose disparity falls in bin b and whose row is at or below the bin's row
// limit (the body-height constraint z_h(d)), i.e. P(y, d) = sum_{z >= z_h(d)} delta(D(y, z) - d).
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/image_layout.h"
#include "engine/kernels/yd_plane_layout.h"

namespace vkp::cpu {

// disparity: image.pixels() uint16 values (round(16 d), 0 = none), row-major; row_limits: one row
// index per bin (yd_row_limits); histogram: plane.cells() counts, layout of YdPlaneShape. Requires
// plane.columns == image.width.
void yd_histogram(std::span<const uint16_t> disparity, const ImageShape& image, std::span<const int32_t> row_limits,
                  const YdPlaneShape& plane, std::span<uint32_t> histogram, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
