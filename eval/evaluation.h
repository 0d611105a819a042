// The scores of `vkpeople eval`: a prediction file against a truth file (docs/methods/evaluation.md
// gives every definition). Pure functions of the two DetectionsFiles.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "eval/average_precision.h"
#include <vkpeople/io.hpp>
#include "eval/evaluation_frames.h"
#include "eval/hota.h"
#include "eval/tracking_evaluation.h"

namespace vkp {

// Persons whose truth floor distance from the camera is in [min_m, min_m + 1 m). A true
// positive and a miss belong to their truth's bin, a false detection to its own distance.
struct DistanceBin {
  int min_m = 0;
  int truths = 0, tp = 0, fn = 0, fp = 0;
  double recall = 0, precision = 0;  // NaN when the denominator is 0
};

struct Evaluation {
  int frames = 0;
  int truths = 0;     // cared-for truth persons (= tp + fn)
  int dont_care = 0;  // truth persons below the minimum visible fraction
  int preds = 0;      // = tp + fp + ignored
  int tp = 0, fp = 0, fn = 0, ignored = 0;
  // At all detections (no score threshold); NaN where a denominator is 0.
  double precision = 0, recall = 0, f1 = 0;
  double ap = 0;
  // Seed 000 (Arie et al., ICIP 2013) Table 1, as fractions: TP rate = tp / truths, FD rate =
  // fp / truths, precision = tp / (tp + fp).
  double tp_rate = 0, fd_rate = 0, seed_precision = 0;
  std::vector<PrPoint> pr_curve;
  std::vector<DistanceBin> by_distance;  // non-empty bins, nearest first
  TrackingResult tracking;
  HotaResult hota;
  std::string floor_source;
};

Evaluation evaluate(const DetectionsFile& truth, const DetectionsFile& pred, const EvalOptions& options,
                    const EvalSources& sources = {});

}  // namespace vkp
