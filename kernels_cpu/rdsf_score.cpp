#include "kernels_cpu/rdsf_score.h"

#include <array>
#include <bit>
#include <cmath>
#include <vector>

#include "engine/depth_binning.h"
#include "engine/error.h"
#include "engine/rdsf/rdsf_model.h"
#include "kernels_cpu/rect_histogram.h"

namespace vkp::cpu {

float bhattacharyya(std::span<const uint32_t> a, std::span<const uint32_t> b) {
  float sum = 0.0f, ta = 0.0f, tb = 0.0f;
  uint32_t na = 0, nb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    na += a[i];
    nb += b[i];
    sum += std::sqrt(static_cast<float>(a[i]) * static_cast<float>(b[i]));
  }
  if (na == 0 || nb == 0) return 0.0f;
  ta = static_cast<float>(na);
  tb = static_cast<float>(nb);
  return sum / std::sqrt(ta * tb);
}

namespace {

// On the stack: scoring visits two rectangles per weak classifier per window.
struct RectCounts {
  std::array<uint32_t, DepthBinning::kMaxBins> storage;
  std::span<uint32_t> counts;
  uint32_t area = 0;
};

void counts_of(const IntegralHistogramView& view, const rdsf::WindowCells& w, const rdsf::CellRect& c,
               RectCounts& out) {
  PixelRect r{w.col[c.cx], w.row[c.cy], w.col[c.cx + c.s], w.row[c.cy + c.s]};
  r = clip_rect(r, view.shape());
  out.counts = std::span<uint32_t>(out.storage).first(view.shape().bins);
  view.rect_counts(r, out.counts);
  out.area = static_cast<uint32_t>(r.area());
}

float occluded_fraction(const RectCounts& a, const RectCounts& b, uint32_t occluding_bins) {
  uint32_t occluded = 0;
  for (uint32_t i = 0; i < occluding_bins; ++i) occluded += a.counts[i] + b.counts[i];
  const uint32_t area = a.area + b.area;
  return area > 0 ? static_cast<float>(occluded) / static_cast<float>(area) : 0.0f;
}

rdsf::WindowScore score_window(const IntegralHistogramView& view, const rdsf::WindowCells& w,
                               std::span<const uint32_t> packed, const rdsf::ScoreParams& p) {
  const auto& rects = rdsf::rectangles();
  const size_t stride = rdsf::packed_stride(p.lut_bins);
  std::vector<float> lut(p.lut_bins);
  rdsf::WindowScore out{0.0f, 0, 0, 0};
  for (int t = 0; t < p.weak; ++t) {
    const uint32_t* wk = packed.data() + t * stride;
    RectCounts a, b;
    counts_of(view, w, rects[wk[0]], a);
    counts_of(view, w, rects[wk[1]], b);
    for (int i = 0; i < p.lut_bins; ++i) lut[i] = std::bit_cast<float>(wk[3 + i]);
    const uint32_t first = rdsf::first_bin(w), n = rdsf::end_bin(w) - first;
    float h = rdsf::lut_value(lut, bhattacharyya(a.counts.subspan(first, n), b.counts.subspan(first, n)));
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

}  // namespace

void rdsf_score(std::span<const uint32_t> integral, const IntegralHistogramShape& shape,
                std::span<const rdsf::WindowCells> windows, std::span<const uint32_t> packed_weak,
                const rdsf::ScoreParams& p, std::span<rdsf::WindowScore> scores) {
  require(scores.size() >= windows.size(), "rdsf_score: scores buffer too small");
  require(packed_weak.size() >= static_cast<size_t>(p.weak) * rdsf::packed_stride(p.lut_bins),
          "rdsf_score: packed model too small");
  for (int t = 0; t < p.weak; ++t)
    for (int k = 0; k < 2; ++k)
      require(packed_weak[t * rdsf::packed_stride(p.lut_bins) + k] < rdsf::kRectangles,
              "rdsf_score: weak classifier " + std::to_string(t) + " names a rectangle past 491");
  const IntegralHistogramView view(shape, integral.first(shape.words()));
  for (size_t i = 0; i < windows.size(); ++i) scores[i] = score_window(view, windows[i], packed_weak, p);
}

}  // namespace vkp::cpu
