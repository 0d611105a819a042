#include "engine/rdsf/rdsf_rectangles.h"

#include <algorithm>

#include "engine/core/error.h"

namespace vkp::rdsf {

const std::vector<CellRect>& rectangles() {
  static const std::vector<CellRect> all = [] {
    std::vector<CellRect> r;
    for (int s = 1; s <= kCellsX; ++s)
      for (int cy = 0; cy + s <= kCellsY; ++cy)
        for (int cx = 0; cx + s <= kCellsX; ++cx)
          r.push_back({static_cast<uint8_t>(cx), static_cast<uint8_t>(cy), static_cast<uint8_t>(s)});
    return r;
  }();
  return all;
}

namespace {
// Features before row a: Σ_{i<a} (N-1-i) = a(2N-a-1)/2.
int row_start(int a) { return a * (2 * kRectangles - a - 1) / 2; }
}  // namespace

std::pair<int, int> pair_of(int p) {
  require(p >= 0 && p < kPairs, "RDSF feature index " + std::to_string(p) + " outside 0.." + std::to_string(kPairs - 1));
  int lo = 0, hi = kRectangles - 2;  // the last a whose row starts at or before p
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (row_start(mid) <= p) lo = mid;
    else hi = mid - 1;
  }
  return {lo, lo + 1 + (p - row_start(lo))};
}

int pair_index(int a, int b) {
  if (a > b) std::swap(a, b);
  require(a >= 0 && b < kRectangles && a != b, "RDSF rectangle pair (" + std::to_string(a) + ", " +
                                                   std::to_string(b) + ") is not a pair of distinct rectangles");
  return row_start(a) + (b - a - 1);
}

}  // namespace vkp::rdsf
