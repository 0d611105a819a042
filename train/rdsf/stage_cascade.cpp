#include "train/rdsf/stage_cascade.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/error.h"

namespace vkp::rdsf {

float cascade_sum(const Model& partial, const FeatureTable& table, int i) {
  std::vector<float> plain(partial.weak.size()), weighted(partial.weak.size());
  table.running_sums(partial, i, false, plain);
  table.running_sums(partial, i, true, weighted);
  return std::min(plain.back(), weighted.back());
}

StageChain::StageChain(const TrainingSet& calibration, const CascadeOptions& options)
    : calibration_(calibration), options_(options) {
  require(options.stage_loss >= 0 && options.stage_loss < 1, "cascade of stages: stage_loss must be in [0, 1)");
  require(options.early_stage_loss < 1, "cascade of stages: early_stage_loss must be below 1");
  for (int i = 0; i < calibration.size(); ++i)
    if (calibration.labels()[i] > 0) alive_.push_back(i);
  positives_ = static_cast<int>(alive_.size());
  require(positives_ > 0, "TrainOptions::data: the calibration datasets hold no positive window");
}

bool StageChain::ends_stage(int round) const {
  CascadeOptions at_checkpoints = options_;
  at_checkpoints.checkpoints = true;
  return rejects_at(round, at_checkpoints);
}

float StageChain::close_stage(const Model& partial) {
  require(!partial.weak.empty(), "cascade of stages: a stage needs a weak classifier");
  thresholds_.resize(partial.weak.size(), -std::numeric_limits<float>::infinity());
  if (alive_.empty()) return thresholds_.back();
  std::vector<float> sums(alive_.size());
  for (size_t k = 0; k < alive_.size(); ++k) sums[k] = cascade_sum(partial, calibration_.table(), alive_[k]);
  std::vector<float> sorted = sums;
  std::sort(sorted.begin(), sorted.end());
  // At most the stage's loss of the living positives strictly below the threshold.
  const double loss = partial.weak.size() <= kEarlyStageEnd && options_.early_stage_loss >= 0
                          ? options_.early_stage_loss
                          : options_.stage_loss;
  const size_t rank = static_cast<size_t>(std::floor(loss * static_cast<double>(sorted.size()) + 1e-9));
  const float threshold = sorted[std::min(rank, sorted.size() - 1)] - static_cast<float>(options_.margin);
  std::vector<int> kept;
  for (size_t k = 0; k < alive_.size(); ++k)
    if (sums[k] >= threshold) kept.push_back(alive_[k]);
  alive_ = std::move(kept);
  thresholds_.back() = threshold;
  return threshold;
}

StageChain::Pruned StageChain::prune(const Model& partial, const TrainingSet& fit, float threshold,
                                     std::vector<double>& w, int min_negatives) const {
  std::vector<int> below;
  int negatives_left = 0;
  for (int i = 0; i < fit.size(); ++i) {
    if (w[i] == 0) continue;
    if (cascade_sum(partial, fit.table(), i) < threshold) below.push_back(i);
    else negatives_left += fit.labels()[i] < 0;
  }
  if (negatives_left < min_negatives) {
    int negatives = 0;
    for (int i = 0; i < fit.size(); ++i) negatives += w[i] != 0 && fit.labels()[i] < 0;
    return {0, negatives};
  }
  for (int i : below) w[i] = 0;
  return {static_cast<int>(below.size()), negatives_left};
}

double StageChain::positives_rejected() const {
  return 1.0 - static_cast<double>(alive_.size()) / positives_;
}

}  // namespace vkp::rdsf
