// The detector's frame-level operating point: the merged detections of full frames matched to
// the truth, and the detection score threshold that maximises F1 on them. The per-window
// threshold (1% false positives on windows) lets through tens of windows per frame, and a stray
// one becomes a detection of its own; a person is seen by many windows, so their summed margin
// tells the two apart (docs/methods/rdsf.md).
#pragma once
#include <vector>

#include <vkpeople/io.hpp>
#include <vkpeople/geometry.hpp>
#include "train/rdsf/rdsf_samples.h"

namespace vkp::rdsf {

struct MatchedScores {
  std::vector<float> true_positive, false_positive;  // detection scores
  int people = 0;                                    // persons that count (TruthOnFloor::positive)
};

// Greedy by score: each detection takes the nearest unmatched person within match_m along the
// floor; one that takes a person who does not count (too hidden, sitting) is ignored.
void match_detections(const std::vector<Detection>& detections, const FloorPlane& ground,
                      const std::vector<TruthOnFloor>& people, double match_m, MatchedScores& out);

struct DetectionPoint {
  float threshold = 0;  // keep detections scoring above this
  double precision = 0, recall = 0, f1 = 0;
};
// The threshold that maximises F1 over the matched scores (the highest such when several tie).
DetectionPoint best_f1_point(const MatchedScores& s);

}  // namespace vkp::rdsf
