// An RDSF classifier: Real AdaBoost weak classifiers over rectangle-pair features with a soft
// cascade, as trained by `vkpeople train rdsf` and scored by the rdsf_score kernel.
//
// Weak classifier t: feature S_t = Bhattacharyya coefficient of the normalised depth histograms
// of its two rectangles (seed 001 eq. 1), mapped through a look-up table of `lut_bins` bins over
// [0, 1] (seed 001 eq. 6: h = ½ ln((W+ + ε)/(W− + ε)) per bin). Scoring reads the table with
// linear interpolation between bin centres, so that a tiny difference in S (CPU vs GPU square
// roots) gives a tiny difference in score instead of a jump to the next bin.
// Soft cascade: after weak classifier t, a window whose running sum is below reject_below[t] stops
// with that sum (most non-people stop after a few weak classifiers).
#pragma once
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "engine/kernels/depth_binning.h"
#include "engine/kernels/rdsf_kernels.h"  // packed_stride

namespace vkp::rdsf {

struct WeakClassifier {
  uint16_t rect_a = 0, rect_b = 1;  // indices into rectangles()
  std::vector<float> lut;           // lut_bins values
  float reject_below = -std::numeric_limits<float>::infinity();
};

struct Model {
  DepthBinning binning;              // the histograms the model was trained on
  int lut_bins = 32;
  float window_width_m = 0.6f;       // seed 001: 60 x 180 cm windows
  float window_height_m = 1.8f;
  float window_top_fraction = 0.6f;  // seed 001 §4.1: the top 60% of the body is classified
  float occlusion_margin_m = 0.3f;   // seed 001 eq. 9: occluding if d < z_w - 0.3 m
  float threshold = 0.0f;            // a window is a person when its score exceeds this
  // A merged detection is reported when its score (the sum of its windows' score - threshold)
  // exceeds this; set by the trainer on full frames (detection_threshold.h). 0 keeps every mode.
  float detection_threshold = 0.0f;
  // Histograms relative to the window's depth (an option beside seed 001's): when > 0, each
  // rectangle's histogram keeps only the bins within this many bins of the one holding the
  // window's depth, normalised over those, so that the background far behind and occluders far
  // in front drop out. 0 = absolute: all bins (seed 001).
  int relative_bins = 0;
  // The integral histogram's lattice pitch the model was trained at (IntegralHistogramShape::step):
  // its windows' cell edges were rounded to every histogram_step-th pixel edge, so the detector
  // reads them the same way unless told otherwise. 1 = every pixel edge (seed 001).
  int histogram_step = 1;
  std::vector<WeakClassifier> weak;

  void validate(const std::string& name) const;  // throws Error naming `name`
};

// A weak classifier's value at feature s: linear interpolation between bin centres, clamped at
// the ends. The scoring kernels and the trainer read tables through this one function (the shader
// mirrors it line for line).
inline float lut_value(std::span<const float> lut, float s) {
  const int k = static_cast<int>(lut.size());
  const float x = s * static_cast<float>(k) - 0.5f;
  if (!(x > 0.0f)) return lut[0];
  const int i = static_cast<int>(x);
  if (i >= k - 1) return lut[k - 1];
  const float f = x - static_cast<float>(i);
  return lut[i] * (1.0f - f) + lut[i + 1] * f;
}

// JSON, documented in docs/methods/rdsf.md. Each throws Error naming the file.
Model read_model(const std::string& path);
// The same from the file's text in memory; errors name `name`.
Model parse_model(const std::string& json_text, const std::string& name);
void write_model(const std::string& path, const Model& model);

// The flat layout the kernels read: per weak classifier [rect_a, rect_b, reject_below bits,
// lut[0..lut_bins)] as 32-bit words, packed_stride(lut_bins) per weak classifier.
std::vector<uint32_t> pack_weak_classifiers(const Model& model);

}  // namespace vkp::rdsf
