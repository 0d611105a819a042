#include "train/rdsf/detection_threshold.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace vkp::rdsf {

void match_detections(const std::vector<Detection>& detections, const FloorPlane& ground,
                      const std::vector<TruthOnFloor>& people, double match_m, MatchedScores& out) {
  std::vector<int> order(detections.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return detections[a].score > detections[b].score; });
  std::vector<char> taken(people.size(), 0);
  for (const TruthOnFloor& p : people) out.people += p.positive ? 1 : 0;
  for (int i : order) {
    const Eigen::Vector3d at = ground.project(detections[i].center);
    int best = -1;
    double best_d = match_m;
    for (size_t k = 0; k < people.size(); ++k) {
      const double d = (people[k].floor_point - at).norm();
      if (!taken[k] && d <= best_d) best = static_cast<int>(k), best_d = d;
    }
    if (best < 0) {
      out.false_positive.push_back(detections[i].score);
      continue;
    }
    taken[best] = 1;
    if (people[best].positive) out.true_positive.push_back(detections[i].score);
  }
}

DetectionPoint best_f1_point(const MatchedScores& s) {
  struct Scored {
    float score;
    bool positive;
  };
  std::vector<Scored> all;
  for (float v : s.true_positive) all.push_back({v, true});
  for (float v : s.false_positive) all.push_back({v, false});
  std::sort(all.begin(), all.end(), [](const Scored& a, const Scored& b) { return a.score > b.score; });
  DetectionPoint best;
  best.threshold = all.empty() ? 0.0f : all.front().score;
  int tp = 0, fp = 0;
  for (size_t k = 0; k < all.size(); ++k) {
    (all[k].positive ? tp : fp) += 1;
    if (k + 1 < all.size() && all[k + 1].score == all[k].score) continue;  // a threshold cannot split ties
    const double f1 = 2.0 * tp / (2.0 * tp + fp + (s.people - tp));
    if (f1 > best.f1) {
      best.f1 = f1;
      best.precision = static_cast<double>(tp) / (tp + fp);
      best.recall = s.people > 0 ? static_cast<double>(tp) / s.people : 0.0;
      best.threshold = k + 1 < all.size() ? all[k + 1].score : 0.0f;
    }
  }
  best.threshold = std::max(best.threshold, 0.0f);
  return best;
}

}  // namespace vkp::rdsf
