// The precision-recall curve over the prediction score and its average precision. Each point
// keeps the predictions scoring at least a threshold and re-runs the per-frame optimal matching
// on them (not VOC/COCO's greedy pass in score order), so the last point is exactly the
// precision and recall that `eval` reports at all detections (docs/methods/evaluation.md).
#pragma once
#include <vector>

#include "eval/evaluation_frames.h"

namespace vkp {

struct PrPoint {
  double threshold = 0;  // predictions with score >= threshold are kept
  double recall = 0;     // NaN when there is no cared-for truth
  double precision = 0;
  int tp = 0, fp = 0;
};

// One point per distinct score, highest first; a threshold at which every kept prediction is
// matched to a don't-care person (precision 0/0) gives no point.
std::vector<PrPoint> precision_recall_curve(const EvalFrames& frames);

// All-point interpolated AP (PASCAL VOC 2010 on): sum over the points of the recall gained
// times the best precision at that recall or beyond. NaN when truths (cared-for truth persons)
// is 0; 0 without a point.
double average_precision(const std::vector<PrPoint>& curve, int truths);

}  // namespace vkp
