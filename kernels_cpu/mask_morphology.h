// One pass of binary erosion or dilation: a window of 2r+1 pixels along the rows or the columns,
// clipped to the image (pixels outside neither erode nor dilate: border objects keep their
// edge). A pixel is set where its byte is kLabelForeground (shadow and background are unset);
// dst = kLabelForeground where erode: every window pixel is set / dilate: any is, else 0.
// Rows then columns = the square (2r+1)^2 operation (engine/kernels/background_kernels.h).
// Opening (erode, dilate) removes specks; closing (dilate, erode) fills pinholes.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/background_kernels.h"

namespace vkp::cpu {

// Counts set pixels along each row or column with a prefix sum: O(1) per pixel for any radius.
void mask_morphology(std::span<const uint8_t> src, const MorphologyParams& p, std::span<uint8_t> dst, ThreadPool* pool = nullptr);

// The same by visiting every window pixel: obviously right, the fast one is tested against it.
void mask_morphology_reference(std::span<const uint8_t> src, const MorphologyParams& p, std::span<uint8_t> dst);

}  // namespace vkp::cpu
