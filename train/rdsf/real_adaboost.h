// Real AdaBoost (Schapire & Singer 1999) with look-up-table weak classifiers over a feature value
// in [0, 1], as seed 001 trains its RDSF classifier (eq. 6).
//
// Round t, for each candidate feature f: bin its value into K bins over [0, 1], W±_k = the
// weight of the positives / negatives in bin k, Z_f = 2 Σ_k sqrt(W+_k W−_k); the feature with the
// smallest Z wins and its table is h_k = ½ ln((W+_k + ε) / (W−_k + ε)). Then
// w_i ← w_i exp(−y_i h(x_i)) / norm, where h(x) is read from the table with the same linear
// interpolation between bin centres that the scoring kernel uses, so that the weights follow
// the classifier the detector actually runs.
//
// Every round searches all features (FeatureSearch; for RDSF the backend kernels of
// train/rdsf/pair_search.h), so the winner is the round's true argmin of Z.
#pragma once
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace vkp::rdsf {

// Feature values for every sample, in [0, 1].
class FeatureSource {
 public:
  virtual ~FeatureSource() = default;
  virtual int samples() const = 0;
  virtual int features() const = 0;
  virtual void values(int feature, std::span<float> out) const = 0;
};

// A round's choice: the feature of smallest Z under the round's weights (ties to the lower
// index), over every feature.
class FeatureSearch {
 public:
  struct Found {
    int feature = -1;
    double z = 0;
  };
  virtual ~FeatureSearch() = default;
  virtual int features() const = 0;
  virtual Found best(std::span<const double> weights) = 0;
};

struct BoostOptions {
  int rounds = 200;
  int lut_bins = 32;
  double epsilon = 0.0;   // ε of h = ½ ln((W+ + ε)/(W− + ε)); 0 means 1 / (2 · samples)
  // Each table is scaled by this (0, 1] before it is used and kept (Friedman's shrinkage): a
  // round moves the weights less, so later rounds see more of the samples and the sum is an
  // average of more weak classifiers. 1 is plain Real AdaBoost.
  double shrinkage = 1.0;
};

struct WeakLut {
  int feature = 0;
  std::vector<float> lut;
  double z = 0;  // Z of the round that chose it
};

struct BoostResult {
  std::vector<WeakLut> weak;
  std::vector<double> training_error;  // after each round: fraction of samples with sign(F) != y
};

// Which of `bins` equal bins over [0, 1] the value s falls in (1 goes in the last).
int lut_bin(float s, int bins);

// W+ and W− per bin of one feature's values.
struct BinWeights {
  std::vector<double> pos, neg;
};
BinWeights bin_weights(std::span<const float> values, std::span<const int8_t> labels,
                       std::span<const double> weights, int bins);
double z_value(const BinWeights& w);                                 // 2 Σ sqrt(W+ W−)
std::vector<float> lut_from(const BinWeights& w, double epsilon);   // ½ ln((W+ + ε)/(W− + ε))

// labels are +1 / −1. Initial weights give each class half the total, so that the first rounds
// learn the classes' difference rather than their proportion. `search` picks each round's
// feature; its table and the weight update use source's float values. progress(round, result)
// is called after every round. after_round(round, result, weights), when set, runs after each
// round's weight update and may set weights to 0 (samples that leave the boosting, as a cascade
// stage rejects them); the weights are normalised again after it.
using AfterRound = std::function<void(int, const BoostResult&, std::vector<double>&)>;
BoostResult real_adaboost(const FeatureSource& source, FeatureSearch& search, std::span<const int8_t> labels,
                          const BoostOptions& options,
                          const std::function<void(int, const BoostResult&)>& progress = {},
                          const AfterRound& after_round = {});

}  // namespace vkp::rdsf
