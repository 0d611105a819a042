#include "train/rdsf/rdsf_feature_table.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "train/rdsf/real_adaboost.h"
#include "engine/rdsf/rdsf_rectangles.h"

namespace vkp::rdsf {

namespace {

// The same clipping as kernels_cpu/rect_histogram's clip_rect: the scoring kernel reads a
// rectangle partly outside the image as its inside part.
PixelRect clipped(const PixelRect& r, const IntegralHistogramShape& s) {
  PixelRect c{std::clamp(r.x0, 0, s.width), std::clamp(r.y0, 0, s.height), std::clamp(r.x1, 0, s.width),
              std::clamp(r.y1, 0, s.height)};
  c.x1 = std::max(c.x1, c.x0);
  c.y1 = std::max(c.y1, c.y0);
  return c;
}

}  // namespace

FeatureTable::FeatureTable(int bins)
    : bins_(bins), sqrt_hist_(kRectangles), occluded_(kRectangles), area_(kRectangles) {
  require(bins >= 1 && bins <= DepthBinning::kMaxBins, "FeatureTable: bins must be in 1.." +
                                                           std::to_string(DepthBinning::kMaxBins));
}

size_t FeatureTable::bytes() const {
  return static_cast<size_t>(samples_) * kRectangles * (bins_ * sizeof(float) + 2 * sizeof(uint32_t));
}

void FeatureTable::add(const IntegralHistogramView& view, const WindowCells& w) {
  require(view.shape().bins == bins_, "FeatureTable: integral histogram has " + std::to_string(view.shape().bins) +
                                          " bins, the table " + std::to_string(bins_));
  const auto& rects = rectangles();
  std::vector<uint32_t> counts(bins_);
  for (int r = 0; r < kRectangles; ++r) {
    const CellRect& c = rects[r];
    const PixelRect px = clipped({w.col[c.cx], w.row[c.cy], w.col[c.cx + c.s], w.row[c.cy + c.s]}, view.shape());
    view.rect_counts(px, counts);
    const uint32_t first = first_bin(w), end = end_bin(w);
    uint64_t total = 0, occluded = 0;
    for (int n = 0; n < bins_; ++n) {
      if (static_cast<uint32_t>(n) >= first && static_cast<uint32_t>(n) < end) total += counts[n];
      if (static_cast<uint32_t>(n) < w.occluding_bins) occluded += counts[n];
    }
    auto& h = sqrt_hist_[r];
    for (int n = 0; n < bins_; ++n) {
      const bool kept = static_cast<uint32_t>(n) >= first && static_cast<uint32_t>(n) < end;
      h.push_back(kept && total > 0 ? std::sqrt(static_cast<float>(counts[n]) / static_cast<float>(total)) : 0.0f);
    }
    occluded_[r].push_back(static_cast<uint32_t>(occluded));
    area_[r].push_back(static_cast<uint32_t>(view.shape().on_lattice(px).area()));  // the pixels counted
  }
  ++samples_;
}

void FeatureTable::pair_values(int a, int b, std::span<float> out) const {
  require(out.size() == static_cast<size_t>(samples_), "FeatureTable::pair_values: output size != samples");
  const float* x = sqrt_hist_[a].data();
  const float* y = sqrt_hist_[b].data();
  for (int i = 0; i < samples_; ++i, x += bins_, y += bins_) {
    float s = 0.0f;
    for (int n = 0; n < bins_; ++n) s += x[n] * y[n];
    out[i] = std::min(s, 1.0f);  // rounding can exceed 1 by an ulp; S is a coefficient in [0, 1]
  }
}

float FeatureTable::pair_value(int sample, int a, int b) const {
  const float* x = sqrt_hist_[a].data() + static_cast<size_t>(sample) * bins_;
  const float* y = sqrt_hist_[b].data() + static_cast<size_t>(sample) * bins_;
  float s = 0.0f;
  for (int n = 0; n < bins_; ++n) s += x[n] * y[n];
  return std::min(s, 1.0f);
}

float FeatureTable::occlusion_rate(int sample, int a, int b) const {
  const uint32_t area = area_[a][sample] + area_[b][sample];
  if (area == 0) return 0.0f;
  return static_cast<float>(occluded_[a][sample] + occluded_[b][sample]) / static_cast<float>(area);
}

void FeatureTable::running_sums(const Model& model, int sample, bool occlusion, std::span<float> out) const {
  require(out.size() == model.weak.size(), "FeatureTable::running_sums: output size != weak classifiers");
  float sum = 0.0f;
  for (size_t t = 0; t < model.weak.size(); ++t) {
    const WeakClassifier& w = model.weak[t];
    float h = lut_value(w.lut, pair_value(sample, w.rect_a, w.rect_b));
    if (occlusion) h *= 1.0f - occlusion_rate(sample, w.rect_a, w.rect_b);
    sum += h;
    out[t] = sum;
  }
}

}  // namespace vkp::rdsf
