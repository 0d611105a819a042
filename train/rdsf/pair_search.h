// The exhaustive feature search of a Real AdaBoost round over RDSF rectangle pairs, on a
// backend's kernels (rdsf_pair_bins once per boost, rdsf_bin_weights every round;
// docs/methods/rdsf_training.md, "Search").
//
// Every pair is scored on every sample each round. All of it is integer arithmetic, so the CPU
// and the Vulkan backend choose the same pair:
//   q   → round(q · 2^15) (uint16), S = Σ q_a q_b (uint32), bin = min(S / 2^25, K − 1) for K = 32;
//   w_i → round(w_i / Σw · 2^31) (uint32, the sum stays below 2^32), W±_k exact integer sums;
//   Z = 2 Σ_k sqrt(W+_k W−_k) / 2^31 on the host in double, argmin with ties to the lower pair.
// The bins do not change between rounds, so the kernel codes each (pair, sample) once per boost
// (one byte: bin + K · positive; 120,786 B per sample) and a round is a weighted histogram.
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "engine/kernels/backend.h"
#include "train/rdsf/real_adaboost.h"

namespace vkp::rdsf {

// The table's q values as the search reads them: q of rectangle r, sample i, bin n at
// rectangles[r][i · bins + n].
struct SqrtHistograms {
  int bins = 0;
  int samples = 0;
  std::vector<std::span<const float>> rectangles;
};

// Buffers a kernel binds stay within 2^27 bytes, the least maxStorageBufferRange Vulkan allows,
// so the search runs on any device (lavapipe's limit is exactly this).
constexpr size_t kSearchBufferBytes = size_t{1} << 27;
constexpr double kWeightOne = 2147483648.0;  // 2^31: the fixed-point unit of a round's total weight

// w normalised and rounded to multiples of 2^-31 of the total.
std::vector<uint32_t> fixed_point_weights(std::span<const double> weights);

// 2 Σ_k sqrt(W+_k W−_k) of one pair's sums (negatives' K bins, then positives'), in units of the total.
double fixed_point_z(std::span<const uint32_t> sums);

class PairSearch final : public FeatureSearch {
 public:
  // Codes every pair (a, b) of `pairs` (feature f = pairs[f]) for every sample; labels +1 / −1.
  // No buffer a kernel binds exceeds buffer_bytes (smaller values make more chunks and blocks).
  PairSearch(Backend& backend, const SqrtHistograms& q, std::span<const int8_t> labels,
             const std::vector<std::pair<int, int>>& pairs, int lut_bins, size_t buffer_bytes = kSearchBufferBytes);

  int features() const override { return features_; }
  // The smallest Z under these weights over all pairs (ties: the lower feature index).
  Found best(std::span<const double> weights) override;
  // Every pair's 2K sums under integer weights: [feature][negatives' K bins, positives' K bins].
  std::vector<uint32_t> bin_sums(std::span<const uint32_t> weights);

 private:
  struct Chunk {
    int first = 0, count = 0;
    std::unique_ptr<Buffer> pairs, codes, sums;
  };
  void code_pairs(const SqrtHistograms& q, std::span<const int8_t> labels, int rectangles, size_t buffer_bytes);

  Backend& backend_;
  int features_ = 0, samples_ = 0, row_bytes_ = 0, lut_bins_ = 0;
  std::vector<Chunk> chunks_;
  std::unique_ptr<Buffer> weights_;
};

// The 120,786 pairs of the RDSF rectangles in feature order (rdsf_rectangles.h, pair_of).
std::vector<std::pair<int, int>> all_rectangle_pairs();

}  // namespace vkp::rdsf
