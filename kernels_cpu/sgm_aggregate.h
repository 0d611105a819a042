// Semi-global matching, step 2: costs aggregated along 4 or 8 straight paths (Hirschmüller 2008).
#pragma once
#include <cstdint>
#include <span>

#include "engine/kernels/sgm_volumes.h"

namespace vkp::cpu {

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
int sgm_line_count(const SgmDirection& r, const ImageShape& shape);
struct SgmPoint {
  int x, y;
};
SgmPoint sgm_line_start(const SgmDirection& r, const ImageShape& shape, int line);

// Along each path, L_r(p, d) = C(p, d) + min(L_r(p-r, d), L_r(p-r, d-1) + P1, L_r(p-r, d+1) + P1,
// min_k L_r(p-r, k) + P2) - min_k L_r(p-r, k), with L_r = C at a path's first pixel; then
// sum(p, d) = sum over the paths of L_r(p, d) (uint16; the bound in sgm_volumes.h keeps it exact).
void sgm_aggregate(std::span<const uint8_t> cost, const SgmAggregateParams& params, std::span<uint16_t> sum);

}  // namespace vkp::cpu
