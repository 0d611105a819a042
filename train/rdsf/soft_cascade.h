// The soft cascade of a boosted classifier and its operating point.
//
// Rejection thresholds (direct backward pruning, Zhang & Viola 2007, with a loss budget): keep
// the `keep_positives` fraction of training positives with the highest final score; after weak
// classifier t, reject_below[t] = the q-quantile of those kept positives' running sums at t, less
// a margin for positives the training set did not see. q = 0 is the smallest running sum, which
// rejects no kept positive; but the weakest positives' sums dip far below the rest (one weak
// classifier can give -2), so the minima let almost every window run to the end. q is the largest
// value at which the cascade rejects at most `loss` of the kept positives at some stage.
// With `checkpoints`, only the stages after 4, 8, 16, 32, ... weak classifiers reject (the others
// get -inf): the budget is shared by a few stages instead of all, so each can cut deeper.
#pragma once
#include <span>
#include <vector>

namespace vkp::rdsf {

struct CascadeOptions {
  double keep_positives = 0.995;  // of the training positives, ranked by final score
  double margin = 0.1;            // subtracted from every threshold (score units)
  double loss = 0.02;             // of the kept positives, the share the cascade may reject
  bool checkpoints = false;       // reject only after 4, 8, 16, ... weak classifiers
  // A cascade of stages trained into the boosting (stage_cascade.h) instead of thresholds set
  // after it; stage_loss is the share of the calibration positives each stage may reject.
  bool stages = false;
  double stage_loss = 0.005;
  // The share the stages ending within the first 8 weak classifiers may reject instead (negative:
  // stage_loss). Most windows a scan scores are not people, so the cost of a frame is decided by
  // how many of them these first stages turn away.
  double early_stage_loss = -1;
};

// Whether stage t (0-based: after weak classifier t) may reject under these options.
bool rejects_at(int t, const CascadeOptions& options);

// running_sums: positive-major, positives x weak (row i = positive i's sums after each weak
// classifier). Returns one threshold per weak classifier.
std::vector<float> rejection_thresholds(std::span<const float> running_sums, int positives, int weak,
                                        const CascadeOptions& options);

// A classifier's operating point at a per-window false-positive rate: the threshold (a window is
// positive when its score is strictly above it) at which at most fp_rate of the negatives pass,
// and the fraction of positives that pass. Scores of rejected windows should be −inf.
struct OperatingPoint {
  float threshold = 0;
  double detection_rate = 0;
  double false_positive_rate = 0;
};
OperatingPoint at_false_positive_rate(std::span<const float> positive_scores, std::span<const float> negative_scores,
                                      double fp_rate);

}  // namespace vkp::rdsf
