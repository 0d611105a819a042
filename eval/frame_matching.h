// Which truth person a prediction is, within one frame: DESIGN.md's rule (centres projected onto
// the floor plane within the match distance) or image boxes overlapping by IoU, and the optimal
// one-to-one pairing under that rule (engine/core/assignment.h).
#pragma once
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <vkpeople/io.hpp>
#include <vkpeople/geometry.hpp>

namespace vkp {

struct MatchRule {
  // recorded_box: the rule of hand-drawn boxes of recorded frames (real_depth_dev/SOURCES.md):
  // boxes overlapping at IoU >= min_iou (0.3 there), or the prediction's box centre column inside
  // the person's box with its depth within max_depth_gap_m of the person's (a box drawn around
  // the pixels with a reading is often much shorter than the detector's standing window).
  enum class Kind { floor_distance, box_iou, recorded_box };
  Kind kind = Kind::floor_distance;
  double max_distance_m = 0.5;  // DESIGN.md's default match distance
  double min_iou = 0.5;         // the PASCAL VOC overlap criterion
  double max_depth_gap_m = 0.5;

  // The rule real_depth_dev's truth states.
  static MatchRule recorded() { return {Kind::recorded_box, 0.5, 0.3, 0.5}; }
};

// Distance between the floor points below a and b (their centres moved along the normal).
double floor_distance(const FloorPlane& floor, const Eigen::Vector3d& a, const Eigen::Vector3d& b);
// Distance along the floor from the point below the camera to the point below p.
double floor_distance_from_camera(const FloorPlane& floor, const Eigen::Vector3d& p);
// Intersection over union of two image boxes; 0 when either is empty.
double box_iou(const ImageBox& a, const ImageBox& b);

// The cost of pairing a truth with a prediction (floor distance, or 1 - IoU), +infinity when
// the rule does not allow the pair. Inclusive bounds: distance <= max, IoU >= min.
double pair_cost(const MatchRule& rule, const FloorPlane& floor, const Detection& truth, const Detection& pred);
// truths x preds matrix of pair_cost.
Eigen::MatrixXd cost_matrix(const MatchRule& rule, const FloorPlane& floor, const std::vector<Detection>& truths,
                            const std::vector<Detection>& preds);

// The optimal matching (most pairs, then least cost) between the listed rows and columns of
// cost; pairs are (row, col) in cost's indices.
std::vector<std::pair<int, int>> match_subset(const Eigen::MatrixXd& cost, const std::vector<int>& rows,
                                              const std::vector<int>& cols);

struct FrameMatch {
  std::vector<std::pair<int, int>> matched;  // (truth, pred), the truth cared for: true positives
  std::vector<int> missed;                   // cared-for truths left unmatched: misses
  std::vector<int> false_detections;         // preds matched to no truth
  std::vector<int> ignored;                  // preds matched to a don't-care truth: not counted
};

// One frame's matching among the listed pred columns of cost (truths x preds). Cared-for truths
// are matched first, so a don't-care truth never takes a prediction that a counted person
// could have had; the preds left over are then matched against the don't-care truths.
FrameMatch match_frame(const Eigen::MatrixXd& cost, const std::vector<bool>& dont_care,
                       const std::vector<int>& pred_cols);

}  // namespace vkp
