// The training samples' rectangle histograms, kept so that any of the 120,786 RDSF features can be
// computed for every sample on the fly: 4.8 GB of precomputed features for 10k samples would not
// fit, 53 KB of histograms per sample does.
//
// Per rectangle and sample the table holds q_n = sqrt(c_n / Σc) (the square root of the
// normalised histogram, seed 001 eq. 2), so that the Bhattacharyya coefficient of a pair (eq. 1)
// is a dot product, plus the rectangle's occluded pixel count and area for eq. 10. Storage is
// rectangle-major: a pair's values for all samples stream through two contiguous arrays.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "engine/kernels/integral_histogram.h"
#include "engine/rdsf/rdsf_model.h"
#include "engine/rdsf/rdsf_window.h"

namespace vkp::rdsf {

class FeatureTable {
 public:
  explicit FeatureTable(int bins);

  int samples() const { return samples_; }
  int bins() const { return bins_; }
  size_t bytes() const;

  // Appends one sample: the 492 rectangles of `cells`, clipped to the image as the scoring kernel
  // clips them, read from the frame's integral histogram.
  void add(const IntegralHistogramView& view, const WindowCells& cells);

  // S of rectangles (a, b) for every sample; 0 where either rectangle has no reading, as the
  // scoring kernel does.
  void pair_values(int a, int b, std::span<float> out) const;
  float pair_value(int sample, int a, int b) const;
  // Rectangle r's q values, sample i's bins at [i · bins, (i + 1) · bins).
  std::span<const float> sqrt_histograms(int r) const { return sqrt_hist_.at(r); }
  // (occluded_a + occluded_b) / (area_a + area_b): seed 001 eq. 10 as the kernel computes it.
  float occlusion_rate(int sample, int a, int b) const;

  // The running sum after each weak classifier of `model` for one sample (soft cascade ignored),
  // with or without occlusion weighting (eq. 11 vs eq. 6); out.size() == model.weak.size().
  void running_sums(const Model& model, int sample, bool occlusion, std::span<float> out) const;

 private:
  int bins_;
  int samples_ = 0;
  std::vector<std::vector<float>> sqrt_hist_;   // [rectangle][sample * bins + n]
  std::vector<std::vector<uint32_t>> occluded_; // [rectangle][sample]
  std::vector<std::vector<uint32_t>> area_;     // [rectangle][sample]
};

}  // namespace vkp::rdsf
