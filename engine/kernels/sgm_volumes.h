// The volumes semi-global matching passes between its kernels (engine/kernels/backend.h, section
// "stereo: census transform and semi-global matching"), the kernels' parameters, and the paths
// sgm_aggregate runs along.
//
// Both volumes are indexed (y * width + x) * disparities + d, d = 0 .. disparities-1, where d
// is the left-view disparity: left pixel (x, y) against right pixel (x - d, y).
//   cost: uint8 per entry, four to a word  -> sgm_cost_bytes
//   sum:  uint16 per entry, two to a word   -> sgm_sum_bytes
// `disparities` is a multiple of 4, so every pixel's entries start on a word and no two
// invocations of a shader ever write the same word.
#pragma once
#include <cstddef>
#include <cstdint>

#include "engine/kernels/image_layout.h"

namespace vkp {

constexpr int kSgmMaxDisparities = 1024;  // d * kDisparityScale stays inside uint16
// Penalties bound every path cost by kCensusBits + P2; with P2 <= kSgmMaxP2 the sum over 8
// paths stays below 2^15, so it fits the uint16 sum volume (and int16 lanes on the CPU).
constexpr int kSgmMaxP2 = 4000;

inline size_t sgm_cost_bytes(size_t pixels, int disparities) { return pixels * static_cast<size_t>(disparities); }
inline size_t sgm_sum_bytes(size_t pixels, int disparities) { return pixels * static_cast<size_t>(disparities) * 2; }

struct SgmCostParams {
  ImageShape shape;
  int disparities = 64;  // multiple of 4 in [4, kSgmMaxDisparities]
};

struct SgmAggregateParams {
  ImageShape shape;
  int disparities = 64;
  int p1 = 30;      // penalty of a one-step disparity change between neighbours on a path
  int p2 = 100;     // penalty of a larger change; p1 <= p2 <= kSgmMaxP2
  int paths = 8;    // 4 (horizontal and vertical) or 8 (and the diagonals)
};

// A path direction r = (dx, dy): each pixel p takes its path cost from p - r.
struct SgmDirection {
  int dx, dy;
};
// The order the paths are summed in; the first `paths` (4 or 8) are used. Integer sums do not
// depend on the order, but a fixed one keeps the backends' passes the same.
constexpr SgmDirection kSgmDirections[8] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}};

// The scanlines of one direction: every pixel lies on exactly one, which starts where p - r
// leaves the image. Horizontal: one per row; vertical: one per column; diagonal: one per pixel
// of the first row the direction enters (W), then one per further pixel of the first column (H-1).
// Each backend runs one invocation per line, so the count is part of the kernel's contract.
inline int sgm_line_count(const SgmDirection& r, const ImageShape& s) {
  if (r.dy == 0) return s.height;
  if (r.dx == 0) return s.width;
  return s.width + s.height - 1;
}
struct SgmPoint {
  int x, y;
};
inline SgmPoint sgm_line_start(const SgmDirection& r, const ImageShape& s, int line) {
  const int first_x = r.dx >= 0 ? 0 : s.width - 1;
  const int first_y = r.dy >= 0 ? 0 : s.height - 1;
  if (r.dy == 0) return {first_x, line};
  if (r.dx == 0) return {line, first_y};
  if (line < s.width) return {line, first_y};
  const int j = line - s.width;  // 0 .. H-2: the first column, first row excluded
  return {first_x, r.dy > 0 ? j + 1 : j};
}

struct SgmSelectParams {
  ImageShape shape;
  int disparities = 64;
  int uniqueness = 0;   // percent, 0..99 (0 = off): the best sum must beat every other (beyond +-1) by it
};

}  // namespace vkp
