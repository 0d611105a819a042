#include "kernels_cpu/rdsf_score.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <vector>

#include "engine/kernels/depth_binning.h"
#include "engine/core/error.h"
#include "engine/rdsf/rdsf_model.h"
#include "engine/rdsf/rdsf_rectangles.h"
#include "kernels_cpu/rect_histogram.h"

namespace vkp::cpu {

namespace {

// Σ sqrt(a_i·b_i) / sqrt(A·B) over n bins. The square roots in a loop of their own (this file is
// built with -fno-math-errno, so they vectorise); then bin i is added to lane i mod 8 and the
// lanes are added in a fixed tree, the shader's order (kRootLanes), so the sum is eight short
// chains instead of one of n additions. The padding up to a multiple of 8 adds +0, which changes
// no lane. N = n when known at compile time (0: n at run time).
constexpr size_t kRootLanes = 8;

template <size_t N>
[[gnu::always_inline]] inline float bhattacharyya_of(const uint32_t* a, const uint32_t* b, size_t n) {
  if constexpr (N != 0) n = N;
  std::array<float, DepthBinning::kMaxBins> roots;
  uint32_t na = 0, nb = 0;
  for (size_t i = 0; i < n; ++i) {
    na += a[i];
    nb += b[i];
    roots[i] = std::sqrt(static_cast<float>(a[i]) * static_cast<float>(b[i]));
  }
  if (na == 0 || nb == 0) return 0.0f;
  const size_t padded = (n + kRootLanes - 1) / kRootLanes * kRootLanes;
  for (size_t i = n; i < padded; ++i) roots[i] = 0.0f;
  std::array<float, kRootLanes> lane{};
  for (size_t i = 0; i < padded; i += kRootLanes)
    for (size_t l = 0; l < kRootLanes; ++l) lane[l] += roots[i + l];
  const float sum = ((lane[0] + lane[4]) + (lane[2] + lane[6])) + ((lane[1] + lane[5]) + (lane[3] + lane[7]));
  const float ta = static_cast<float>(na), tb = static_cast<float>(nb);
  return sum / std::sqrt(ta * tb);
}

}  // namespace

float bhattacharyya(std::span<const uint32_t> a, std::span<const uint32_t> b) {
  return bhattacharyya_of<0>(a.data(), b.data(), std::min({a.size(), b.size(), size_t{DepthBinning::kMaxBins}}));
}

namespace {

// The integral histogram's cells at the window's 9 x 17 cell-edge lattice, clamped to the image
// and rounded to the integral's lattice. Every rectangle of the window has its corners on this
// lattice, and since the edges are monotone, clamping the corners is the kernel's clipping of the
// rectangle. The 153 cells' 2-4 cache lines each stay in cache across the window's weak
// classifiers, so they are read in place.
class Lattice {
 public:
  Lattice(const IntegralHistogramShape& shape, std::span<const uint32_t> integral, const rdsf::WindowCells& w)
      : shape_(shape), integral_(integral.data()) {
    for (int i = 0; i <= rdsf::kCellsX; ++i) {
      i_[i] = shape.lattice_x(w.col[i]);
      x_[i] = shape.pixel_x(i_[i]);
    }
    for (int j = 0; j <= rdsf::kCellsY; ++j) {
      j_[j] = shape.lattice_y(w.row[j]);
      y_[j] = shape.pixel_y(j_[j]);
    }
  }
  const uint32_t* at(int i, int j) const { return integral_ + shape_.cell_offset(i_[i], j_[j]); }
  int x(int i) const { return x_[i]; }
  int y(int j) const { return y_[j]; }

 private:
  const IntegralHistogramShape& shape_;
  const uint32_t* integral_;
  std::array<int, rdsf::kCellsX + 1> i_, x_;
  std::array<int, rdsf::kCellsY + 1> j_, y_;
};

struct RectCounts {
  std::array<uint32_t, DepthBinning::kMaxBins> counts;
  uint32_t area = 0;
};

// K = the bin count when known at compile time (0: `bins` at run time), so that the per-bin
// loops of the shipped binning are straight vector code.
template <size_t K>
[[gnu::always_inline]] inline void counts_of(const Lattice& l, const rdsf::CellRect& c, size_t bins, RectCounts& out) {
  if constexpr (K != 0) bins = K;
  const uint32_t *a = l.at(c.cx, c.cy), *b = l.at(c.cx + c.s, c.cy);
  const uint32_t *d = l.at(c.cx + c.s, c.cy + c.s), *e = l.at(c.cx, c.cy + c.s);
  // Unsigned wrap-around makes d - b - e + a exact even when intermediate values wrap.
  for (size_t i = 0; i < bins; ++i) out.counts[i] = d[i] - b[i] - e[i] + a[i];
  out.area = static_cast<uint32_t>((l.x(c.cx + c.s) - l.x(c.cx)) * (l.y(c.cy + c.s) - l.y(c.cy)));
}

[[gnu::always_inline]] inline float occluded_fraction(const RectCounts& a, const RectCounts& b, uint32_t occluding_bins) {
  uint32_t occluded = 0;
  for (uint32_t i = 0; i < occluding_bins; ++i) occluded += a.counts[i] + b.counts[i];
  const uint32_t area = a.area + b.area;
  return area > 0 ? static_cast<float>(occluded) / static_cast<float>(area) : 0.0f;
}

template <size_t K>
[[gnu::always_inline]] inline rdsf::WindowScore score_window_of(const Lattice& lattice, size_t bins,
                                                                const rdsf::WindowCells& w,
                                                                std::span<const uint32_t> packed,
                                                                std::span<const float> luts,
                                                                const rdsf::ScoreParams& p) {
  const auto& rects = rdsf::rectangles();
  const size_t stride = rdsf::packed_stride(p.lut_bins);
  const uint32_t first = rdsf::first_bin(w), n = rdsf::end_bin(w) - first;
  // The whole histogram is the common case (Model::relative_bins 0), with its bin count fixed.
  const bool whole = first == 0 && n == bins;
  rdsf::WindowScore out{0.0f, 0, 0, 0};
  RectCounts a{}, b{};
  for (int t = 0; t < p.weak; ++t) {
    const uint32_t* wk = packed.data() + t * stride;
    counts_of<K>(lattice, rects[wk[0]], bins, a);
    counts_of<K>(lattice, rects[wk[1]], bins, b);
    const float s = whole ? bhattacharyya_of<K>(a.counts.data(), b.counts.data(), bins)
                          : bhattacharyya_of<0>(a.counts.data() + first, b.counts.data() + first, n);
    float h = rdsf::lut_value(luts.subspan(static_cast<size_t>(t) * p.lut_bins, p.lut_bins), s);
    if (p.occlusion) h *= 1.0f - occluded_fraction(a, b, w.occluding_bins);  // eq. 11
    out.score += h;
    out.evaluated = static_cast<uint32_t>(t + 1);
    if (out.score < std::bit_cast<float>(wk[2])) {
      out.rejected = 1;
      break;
    }
  }
  return out;
}

// Compiled for AVX2 and for the baseline, picked at load time (GCC target_clones); the
// arithmetic, and so every bit of the score, is the same. 25 bins is seed 001's binning.
__attribute__((target_clones("avx2", "default"))) rdsf::WindowScore score_window(
    const Lattice& lattice, int bins, const rdsf::WindowCells& w, std::span<const uint32_t> packed,
    std::span<const float> luts, const rdsf::ScoreParams& p) {
  if (bins == 25) return score_window_of<25>(lattice, 25, w, packed, luts, p);
  return score_window_of<0>(lattice, static_cast<size_t>(bins), w, packed, luts, p);
}

}  // namespace

void rdsf_score(std::span<const uint32_t> integral, const IntegralHistogramShape& shape,
                std::span<const rdsf::WindowCells> windows, std::span<const uint32_t> packed_weak,
                const rdsf::ScoreParams& p, std::span<rdsf::WindowScore> scores, ThreadPool* pool) {
  require(scores.size() >= windows.size(), "rdsf_score: scores buffer too small");
  require(packed_weak.size() >= static_cast<size_t>(p.weak) * rdsf::packed_stride(p.lut_bins),
          "rdsf_score: packed model too small");
  for (int t = 0; t < p.weak; ++t)
    for (int k = 0; k < 2; ++k)
      require(packed_weak[t * rdsf::packed_stride(p.lut_bins) + k] < rdsf::kRectangles,
              "rdsf_score: weak classifier " + std::to_string(t) + " names a rectangle past 491");
  require(integral.size() >= shape.words(), "rdsf_score: integral histogram too small");
  for (size_t i = 0; i < windows.size(); ++i)
    require(rdsf::first_bin(windows[i]) <= rdsf::end_bin(windows[i]) &&
                rdsf::end_bin(windows[i]) <= static_cast<uint32_t>(shape.bins),
            "rdsf_score: window " + std::to_string(i) + " has a bin range outside the histogram");
  std::vector<float> luts(static_cast<size_t>(p.weak) * p.lut_bins);  // the tables as floats, once
  for (int t = 0; t < p.weak; ++t)
    for (int i = 0; i < p.lut_bins; ++i)
      luts[static_cast<size_t>(t) * p.lut_bins + i] =
          std::bit_cast<float>(packed_weak[t * rdsf::packed_stride(p.lut_bins) + 3 + i]);
  // Windows are independent: each chunk of them scores on its own lattice.
  parallel_for(pool, windows.size(), 8, [&](size_t first, size_t end) {
    for (size_t i = first; i < end; ++i)
      scores[i] = score_window(Lattice(shape, integral, windows[i]), shape.bins, windows[i], packed_weak, luts, p);
  }, /*per_thread=*/8);
}

}  // namespace vkp::cpu
