#include "eval/frame_matching.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/assignment.h"

namespace vkp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<int> left_out(int count, const std::vector<int>& taken_from, const std::vector<int>& taken) {
  std::vector<bool> is_taken(count, false);
  for (int t : taken) is_taken[t] = true;
  std::vector<int> rest;
  for (int i : taken_from)
    if (!is_taken[i]) rest.push_back(i);
  return rest;
}
}  // namespace

double floor_distance(const FloorPlane& floor, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (floor.project(a) - floor.project(b)).norm();
}

double floor_distance_from_camera(const FloorPlane& floor, const Eigen::Vector3d& p) {
  return floor_distance(floor, p, Eigen::Vector3d::Zero());
}

double box_iou(const ImageBox& a, const ImageBox& b) {
  if (a.w <= 0 || a.h <= 0 || b.w <= 0 || b.h <= 0) return 0.0;
  const double iw = std::min(a.u + a.w, b.u + b.w) - std::max(a.u, b.u);
  const double ih = std::min(a.v + a.h, b.v + b.h) - std::max(a.v, b.v);
  if (iw <= 0 || ih <= 0) return 0.0;
  const double inter = iw * ih;
  return inter / (a.w * a.h + b.w * b.h - inter);
}

namespace {

// IoU matches cost 1 - IoU; a match by column and depth alone costs more than any of them.
double recorded_box_cost(const MatchRule& rule, const Detection& truth, const Detection& pred) {
  const double iou = box_iou(truth.box, pred.box);
  if (iou >= rule.min_iou) return 1.0 - iou;
  const double column = pred.box.u + pred.box.w / 2;
  const double gap = std::abs(pred.center.z() - truth.center.z());
  if (column >= truth.box.u && column <= truth.box.u + truth.box.w && gap <= rule.max_depth_gap_m) return 1.0 + gap;
  return kInf;
}

}  // namespace

double pair_cost(const MatchRule& rule, const FloorPlane& floor, const Detection& truth, const Detection& pred) {
  if (rule.kind == MatchRule::Kind::recorded_box) return recorded_box_cost(rule, truth, pred);
  if (rule.kind == MatchRule::Kind::box_iou) {
    const double iou = box_iou(truth.box, pred.box);
    return iou >= rule.min_iou ? 1.0 - iou : kInf;
  }
  const double d = floor_distance(floor, truth.center, pred.center);
  return d <= rule.max_distance_m ? d : kInf;
}

Eigen::MatrixXd cost_matrix(const MatchRule& rule, const FloorPlane& floor, const std::vector<Detection>& truths,
                            const std::vector<Detection>& preds) {
  Eigen::MatrixXd cost(truths.size(), preds.size());
  for (size_t t = 0; t < truths.size(); ++t)
    for (size_t p = 0; p < preds.size(); ++p) cost(t, p) = pair_cost(rule, floor, truths[t], preds[p]);
  return cost;
}

std::vector<std::pair<int, int>> match_subset(const Eigen::MatrixXd& cost, const std::vector<int>& all_rows,
                                              const std::vector<int>& all_cols) {
  // A row or column that can match nothing in the other set only enlarges the assignment.
  const auto can_match = [&](int r, int c) { return cost(r, c) != kInf; };
  std::vector<int> rows, cols;
  for (int r : all_rows)
    if (std::any_of(all_cols.begin(), all_cols.end(), [&](int c) { return can_match(r, c); })) rows.push_back(r);
  for (int c : all_cols)
    if (std::any_of(rows.begin(), rows.end(), [&](int r) { return can_match(r, c); })) cols.push_back(c);
  Eigen::MatrixXd sub(rows.size(), cols.size());
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < cols.size(); ++c) sub(r, c) = cost(rows[r], cols[c]);
  std::vector<std::pair<int, int>> pairs;
  for (auto [r, c] : max_matching_min_cost(sub)) pairs.emplace_back(rows[r], cols[c]);
  return pairs;
}

FrameMatch match_frame(const Eigen::MatrixXd& cost, const std::vector<bool>& dont_care,
                       const std::vector<int>& pred_cols) {
  std::vector<int> cared, ignored_truths;
  for (int t = 0; t < static_cast<int>(dont_care.size()); ++t) (dont_care[t] ? ignored_truths : cared).push_back(t);
  FrameMatch m;
  m.matched = match_subset(cost, cared, pred_cols);
  std::vector<int> matched_truths, matched_preds;
  for (auto [t, p] : m.matched) {
    matched_truths.push_back(t);
    matched_preds.push_back(p);
  }
  const int preds = static_cast<int>(cost.cols());
  m.missed = left_out(static_cast<int>(cost.rows()), cared, matched_truths);
  const std::vector<int> leftover = left_out(preds, pred_cols, matched_preds);
  for (const auto& pair : match_subset(cost, ignored_truths, leftover)) m.ignored.push_back(pair.second);
  m.false_detections = left_out(preds, leftover, m.ignored);
  return m;
}

}  // namespace vkp
