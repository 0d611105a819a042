#include "kernels_cpu/sgm_select.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "engine/core/error.h"

namespace vkp::cpu {

uint16_t sgm_left_disparity(std::span<const uint16_t> s, int uniqueness) {
  const int D = static_cast<int>(s.size());
  // The least sum first, then where it first occurs. Sums stay below 2^15 (sgm_volumes.h), so
  // the minimum can be taken on int16 lanes, which SSE2 has a vector instruction for.
  // The first occurrence is itself a minimum (of d over the d holding the least sum), so both
  // loops vectorise.
  int16_t least16 = static_cast<int16_t>(s[0]);
  for (int d = 1; d < D; ++d) least16 = std::min(least16, static_cast<int16_t>(s[d]));
  int16_t first = static_cast<int16_t>(D);
  for (int d = 0; d < D; ++d)
    first = std::min(first, static_cast<int16_t>(static_cast<int16_t>(s[d]) == least16 ? d : D));
  const int best = first;
  const int64_t least = least16;
  if (uniqueness > 0)
    for (int d = 0; d < D; ++d)
      if (std::abs(d - best) > 1 && static_cast<int64_t>(s[d]) * (100 - uniqueness) < least * 100) return 0;
  int off = 0;
  if (best > 0 && best < D - 1) {
    const int below = s[best - 1], above = s[best + 1];
    const int q = std::max(below + above - 2 * static_cast<int>(least), 1);
    const int n = kDisparityScale * (below - above);
    off = (std::abs(n) + q) / (2 * q) * (n < 0 ? -1 : 1);
  }
  return static_cast<uint16_t>(best * kDisparityScale + off);
}

uint16_t sgm_right_disparity(std::span<const uint16_t> sum, const SgmSelectParams& p, int x, int y) {
  const int D = p.disparities, W = p.shape.width;
  const size_t row = static_cast<size_t>(y) * W;
  const int last = std::min(D - 1, W - 1 - x);
  int best = 0;
  uint16_t least = sum[(row + x) * D];
  for (int d = 1; d <= last; ++d) {
    const uint16_t v = sum[(row + x + d) * D + d];
    if (v < least) {
      least = v;
      best = d;
    }
  }
  return static_cast<uint16_t>(best * kDisparityScale);
}

namespace {

// sgm_right_disparity for a whole row, reading the sums in memory order: left pixel x at
// disparity d votes for right pixel x - d. Each right pixel sees its candidates in increasing d
// and keeps the first least one, as sgm_right_disparity does.
void right_row(const uint16_t* sum_row, const SgmSelectParams& p, std::vector<uint16_t>& least,
               uint16_t* out) {
  const int W = p.shape.width, D = p.disparities;
  least.assign(W, UINT16_MAX);
  std::fill(out, out + W, uint16_t{0});
  for (int x = 0; x < W; ++x) {
    const uint16_t* s = sum_row + static_cast<size_t>(x) * D;
    for (int d = 0, last = std::min(D - 1, x); d <= last; ++d) {
      // Sums stay below 2^15 (sgm_volumes.h), so the d = 0 candidate always replaces the start.
      // Selects rather than a branch: which candidate wins is data, and unpredictable.
      const bool better = s[d] < least[x - d];
      least[x - d] = better ? s[d] : least[x - d];
      out[x - d] = better ? static_cast<uint16_t>(d * kDisparityScale) : out[x - d];
    }
  }
}

}  // namespace

void sgm_select(std::span<const uint16_t> sum, const SgmSelectParams& p, std::span<uint16_t> left,
                std::span<uint16_t> right, ThreadPool* pool) {
  const size_t pixels = p.shape.pixels();
  const auto D = static_cast<size_t>(p.disparities);
  require(sum.size() >= pixels * D, "sgm_select: sum volume smaller than the image");
  require(left.size() >= pixels && (right.empty() || right.size() >= pixels),
          "sgm_select: disparity map smaller than the image");
  parallel_for(pool, static_cast<size_t>(p.shape.height), rows_grain(p.shape.width), [&](size_t y0, size_t y1) {
    std::vector<uint16_t> least;
    for (size_t y = y0; y < y1; ++y) {
      const size_t row = y * p.shape.width;
      for (int x = 0; x < p.shape.width; ++x)
        left[row + x] = sgm_left_disparity(sum.subspan((row + x) * D, D), p.uniqueness);
      if (!right.empty()) right_row(sum.data() + row * D, p, least, right.data() + row);
    }
  });
  // The half word that pads an odd pixel count is 0, as the shader writes whole words.
  if (left.size() > pixels) left[pixels] = 0;
  if (right.size() > pixels) right[pixels] = 0;
}

}  // namespace vkp::cpu
