// How depths fall into histogram bins (seed 001 uses 25 bins of 0.3 m over 0-7.5 m), and the
// depth_quantize kernel's parameters and output layout (engine/kernels/backend.h).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace vkp {

// A pixel gets bin i when edges[i] <= z < edges[i+1]; pixels without a reading (NaN, 0,
// negative, infinite) and depths outside [edges[0], edges[bins]) get kNoBin.
struct DepthBinning {
  static constexpr uint8_t kNoBin = 255;
  static constexpr int kMaxBins = 64;

  int bins = 25;          // seed 001 §3.1: 25 bins
  float min_m = 0.0f;     // first edge
  float bin_m = 0.3f;     // seed 001 §3.1: 0.3 m per bin, so 0-7.5 m

  // bins+1 edges, computed once in float on the host and handed to both backends so that
  // they compare against the very same numbers (bit-exact bins on CPU and GPU).
  std::vector<float> edges() const;
  void validate() const;  // throws Error on bins outside [1, kMaxBins] or a non-positive width
};

struct DepthQuantizeParams {
  int pixels = 0;           // depth buffer holds this many floats (metres)
  DepthBinning binning;
};

// Bytes the bins buffer of `pixels` pixels occupies: one byte each, rounded up to 4.
inline size_t depth_bins_bytes(size_t pixels) { return (pixels + 3) / 4 * 4; }

}  // namespace vkp
