// A cascade of stages trained into the boosting (a "boosting chain": Xiao, Zhu & Zhang, ICCV 2003),
// the alternative to the soft cascade set after training (soft_cascade.h).
//
// Stages end after 4, 8, 16, 32, 64 and 128 weak classifiers. When a stage ends, its rejection
// threshold is set on the calibration positives that earlier stages kept: the `stage_loss`
// quantile of their running sums (the lower of the plain and the occlusion-weighted sum, as the
// soft cascade), less the margin. Then every boosted sample whose running sum falls below it
// leaves the boosting (weight 0): the weak classifiers after the stage are chosen for the
// windows that get past it, as the detector will show them, rather than for the easy negatives
// the first stages already turn away. The thresholds become the model's reject_below.
#pragma once
#include <vector>

#include "engine/rdsf/rdsf_model.h"
#include "train/rdsf/rdsf_training_set.h"
#include "train/rdsf/soft_cascade.h"

namespace vkp::rdsf {

// The running sum after the last weak classifier of `partial` for sample i: the lower of the
// plain (eq. 6) and the occlusion-weighted (eq. 11) sum.
float cascade_sum(const Model& partial, const FeatureTable& table, int i);

// Stages ending at or before this many weak classifiers are the early ones
// (CascadeOptions::early_stage_loss).
inline constexpr size_t kEarlyStageEnd = 8;

class StageChain {
 public:
  // calibration: the windows kept out of boosting; its positives set the thresholds.
  StageChain(const TrainingSet& calibration, const CascadeOptions& options);

  // Whether the stage ends after weak classifier `round` (0-based).
  bool ends_stage(int round) const;
  // Closes the stage that ends with partial's last weak classifier: its threshold, with the
  // calibration positives below it marked rejected for the stages after it.
  float close_stage(const Model& partial);
  // Zeroes the weights of the boosted samples below the threshold. Keeps every sample when that
  // would leave fewer than min_negatives negatives (the boosting needs both classes).
  struct Pruned {
    int removed = 0;         // samples that left the boosting
    int negatives_left = 0;  // negatives still in it
  };
  Pruned prune(const Model& partial, const TrainingSet& fit, float threshold, std::vector<double>& weights,
               int min_negatives = 10) const;

  // The per-weak thresholds so far (-inf where no stage ends).
  const std::vector<float>& thresholds() const { return thresholds_; }
  // Share of the calibration positives the stages so far rejected.
  double positives_rejected() const;

 private:
  const TrainingSet& calibration_;
  CascadeOptions options_;
  std::vector<int> alive_;  // calibration positives no stage rejected
  int positives_ = 0;
  std::vector<float> thresholds_;
};

}  // namespace vkp::rdsf
