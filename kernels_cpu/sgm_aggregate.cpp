#include "kernels_cpu/sgm_aggregate.h"

#include <algorithm>
#include <vector>

#include "engine/core/error.h"

namespace vkp::cpu {

namespace {

// Above any path cost (<= 62 + kSgmMaxP2) and still clear of int16 overflow after + P1.
constexpr int16_t kNoPath = 0x3fff;

// One pixel's path costs from its predecessor's, also added into total. `prev` has a kNoPath pad
// before d = 0 and after d = D-1, so the d-1 and d+1 terms need no branches and the loop
// vectorises over int16 lanes. Always inlined, so that it is compiled for each target of sweep.
[[gnu::always_inline]] inline int16_t path_step(const uint8_t* __restrict cost, const int16_t* __restrict prev,
                                                int16_t prev_min, int p1, int p2, int D, int16_t* __restrict next,
                                                int16_t* __restrict total) {
  const int16_t jump = static_cast<int16_t>(prev_min + p2);
  const int16_t step = static_cast<int16_t>(p1);
  int16_t best = kNoPath;
  for (int d = 0; d < D; ++d) {
    const int16_t near = std::min<int16_t>(prev[d], static_cast<int16_t>(std::min(prev[d - 1], prev[d + 1]) + step));
    const auto l = static_cast<int16_t>(cost[d] + std::min(near, jump) - prev_min);
    next[d] = l;
    total[d] = static_cast<int16_t>(total[d] + l);
    best = std::min(best, l);
  }
  return best;
}

// One direction's path costs on the previous row and on the current one, each pixel's D
// values between kNoPath pads (stride D + 2), with each pixel's least value.
struct PathRows {
  std::vector<int16_t> prev, cur, prev_min, cur_min;
  PathRows(int W, int D) : prev(static_cast<size_t>(W) * (D + 2), kNoPath), cur(prev), prev_min(W, 0), cur_min(W, 0) {}
  void next_row() {
    prev.swap(cur);
    prev_min.swap(cur_min);
  }
};

// All the paths that come from above (dy = 1) or from below (dy = -1) in one pass over the rows,
// with the horizontal path that runs the same way along each row: every row's costs are read
// and its sums written once per pass instead of once per path. The same recurrence as walking
// each scanline (the shader's order), so the same integers.
// Compiled for AVX2 (16 int16 lanes) and for the baseline, picked at load time by the CPU's
// features (GCC target_clones); the integers are the same.
__attribute__((target_clones("avx2", "default"))) void sweep(std::span<const uint8_t> cost,
                                                              const SgmAggregateParams& p, int dy, bool first,
                                                              std::span<uint16_t> sum) {
  const int D = p.disparities, W = p.shape.width, H = p.shape.height, stride = D + 2;
  std::vector<SgmDirection> from_row;  // directions whose predecessor is in the previous row
  bool horizontal = false;             // (dy, 0): along the row, in the order this pass visits x
  for (int i = 0; i < p.paths; ++i) {
    if (kSgmDirections[i].dy == dy) from_row.push_back(kSgmDirections[i]);
    if (kSgmDirections[i].dy == 0 && kSgmDirections[i].dx == dy) horizontal = true;
  }
  std::vector<PathRows> rows(from_row.size(), PathRows(W, D));
  std::vector<int16_t> start(stride, kNoPath), along(2 * stride, kNoPath), total(D);
  std::fill(start.begin() + 1, start.end() - 1, int16_t{0});  // no predecessor: L = C
  for (int yi = 0; yi < H; ++yi) {
    const int y = dy > 0 ? yi : H - 1 - yi;
    int16_t* along_prev = along.data() + 1;
    int16_t* along_next = along.data() + stride + 1;
    int16_t along_min = 0;
    for (int xi = 0; xi < W; ++xi) {
      const int x = dy > 0 ? xi : W - 1 - xi;
      const size_t at = (static_cast<size_t>(y) * W + x) * D;
      const uint8_t* c = cost.data() + at;
      std::fill(total.begin(), total.end(), int16_t{0});
      if (horizontal) {
        along_min = path_step(c, xi == 0 ? start.data() + 1 : along_prev, xi == 0 ? 0 : along_min, p.p1, p.p2, D,
                              along_next, total.data());
        std::swap(along_prev, along_next);
      }
      for (size_t k = 0; k < from_row.size(); ++k) {
        const int px = x - from_row[k].dx;
        const bool has_prev = yi > 0 && px >= 0 && px < W;
        const int16_t* prev = has_prev ? rows[k].prev.data() + static_cast<size_t>(px) * stride + 1 : start.data() + 1;
        int16_t* next = rows[k].cur.data() + static_cast<size_t>(x) * stride + 1;
        rows[k].cur_min[x] =
            path_step(c, prev, has_prev ? rows[k].prev_min[px] : 0, p.p1, p.p2, D, next, total.data());
      }
      uint16_t* s = sum.data() + at;
      if (first)
        for (int d = 0; d < D; ++d) s[d] = static_cast<uint16_t>(total[d]);
      else
        for (int d = 0; d < D; ++d) s[d] = static_cast<uint16_t>(s[d] + total[d]);
    }
    for (auto& r : rows) r.next_row();
  }
}

}  // namespace

void sgm_aggregate(std::span<const uint8_t> cost, const SgmAggregateParams& p, std::span<uint16_t> sum, ThreadPool* pool) {
  const size_t entries = p.shape.pixels() * static_cast<size_t>(p.disparities);
  require(cost.size() >= entries && sum.size() >= entries, "sgm_aggregate: volume smaller than the image");
  require(p.paths == 4 || p.paths == 8, "sgm_aggregate: paths must be 4 or 8");
  // The two sweeps share nothing but the sum they add to: on two threads or more the second
  // adds into a volume of its own, added after; uint16 sums are the same in either order.
  // Rows within a sweep depend on the row before, so a sweep is one task: at most two threads.
  if (pool == nullptr || pool->size() < 2) {
    sweep(cost, p, 1, true, sum);    // from above and from the left
    sweep(cost, p, -1, false, sum);  // from below and from the right
    return;
  }
  std::vector<uint16_t> up(entries);
  pool->parallel_for(2, 1, [&](size_t first, size_t end) {
    for (size_t k = first; k < end; ++k) {
      if (k == 0) sweep(cost, p, 1, true, sum);
      else sweep(cost, p, -1, true, up);
    }
  });
  pool->parallel_for(entries, 1 << 16, [&](size_t first, size_t end) {
    for (size_t i = first; i < end; ++i) sum[i] = static_cast<uint16_t>(sum[i] + up[i]);
  });
}

}  // namespace vkp::cpu
