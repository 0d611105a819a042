// How seed 002's segmentation kernels (sec. 3.2) hold their data: the floor cut that removes the
// floor's disparities before the Y-D plane, and the segment cut-out of eqs. 29-30. Disparity maps
// are uint16 round(16 d) packed two per word (disparity_bytes); labels use the same packing.
#pragma once
#include <cstddef>
#include <cstdint>

#include "engine/kernels/image_layout.h"

namespace vkp {

// A pixel (x, y) with map value v > 0 is at depth z = 16 f B / v, and its height above the floor
// a X + b Y + c Z + d is z g(x, y) + d with g linear in x and y. So "at least min_height above the
// floor" is fx_baseline_16 * g(x, y) >= (min_height - d) * v: no divide, which Vulkan does not
// round exactly, so both backends keep the same pixels. The kernel evaluates, in float,
// g = (gx * x + gy * y) + g0, then keeps v when fx_baseline_16 * g >= height_rhs * v.
struct DisparityFloorCutParams {
  ImageShape image;
  float gx = 0, gy = 0, g0 = 0;  // a / fx, b / fy, c - a cx / fx - b cy / fy (rounded once on the host)
  float fx_baseline_16 = 0;      // 16 fx B
  float height_rhs = 0;          // min_height - d (d: the camera's height above the floor)
};

constexpr int kMaxSegmentBoxes = 256;

// One segment's region in the disparity image (eq. 29): columns [col_lo, col_hi] and map values
// [value_lo, value_hi], both inclusive.
struct SegmentBox {
  int32_t col_lo = 0, col_hi = -1;
  int32_t value_lo = 1, value_hi = 0;
};
static_assert(sizeof(SegmentBox) == 16);

struct DisparitySegmentCutParams {
  ImageShape image;
  int segments = 0;  // SegmentBox entries, 0..kMaxSegmentBoxes
};

// Labels: uint16 per pixel, packed two per word like a disparity map; 0 = no segment, k + 1 =
// segment k.
inline size_t segment_label_bytes(size_t pixels) { return disparity_bytes(pixels); }

}  // namespace vkp
