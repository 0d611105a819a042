// The rectangles of seed 001's Relational Depth Similarity Features: a window is 8 x 16 cells,
// and every s x s square of cells (s = 1..8) at every cell position is a rectangle,
// Σ_{s=1..8} (9-s)(17-s) = 492 of them; a feature is a pair, C(492, 2) = 120,786 (seed 001 §2).
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/kernels/rdsf_kernels.h"  // kCellsX, kCellsY

namespace vkp::rdsf {

constexpr int kRectangles = 492;
constexpr int kPairs = kRectangles * (kRectangles - 1) / 2;  // 120,786

struct CellRect {
  uint8_t cx, cy, s;  // top-left cell and side, in cells
};

// Ordered by side, then row, then column; index i is what models store.
const std::vector<CellRect>& rectangles();

// The pair of rectangle indices (a < b) of feature index p in [0, kPairs), row-major over a.
std::pair<int, int> pair_of(int p);
int pair_index(int a, int b);  // inverse of pair_of, a != b in any order

}  // namespace vkp::rdsf
