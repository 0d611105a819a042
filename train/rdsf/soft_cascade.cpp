#include "train/rdsf/soft_cascade.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "engine/core/error.h"

namespace vkp::rdsf {

bool rejects_at(int t, const CascadeOptions& o) {
  if (!o.checkpoints) return true;
  const int n = t + 1;  // weak classifiers evaluated
  return n >= 4 && (n & (n - 1)) == 0;
}

std::vector<float> rejection_thresholds(std::span<const float> sums, int positives, int weak,
                                        const CascadeOptions& o) {
  require(positives >= 1 && weak >= 1, "soft cascade: needs at least one positive and one weak classifier");
  require(sums.size() == static_cast<size_t>(positives) * weak, "soft cascade: running sums are not positives x weak");
  require(o.keep_positives > 0 && o.keep_positives <= 1, "soft cascade: keep_positives must be in (0, 1]");
  require(o.margin >= 0, "soft cascade: margin must be >= 0");
  require(o.loss >= 0 && o.loss < 1, "soft cascade: loss must be in [0, 1)");
  std::vector<int> order(positives);
  std::iota(order.begin(), order.end(), 0);
  auto final_score = [&](int i) { return sums[static_cast<size_t>(i) * weak + weak - 1]; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return final_score(a) > final_score(b); });
  const int kept = std::max(1, static_cast<int>(std::ceil(o.keep_positives * positives)));
  order.resize(kept);
  const auto at = [&](int r, int t) { return sums[static_cast<size_t>(order[r]) * weak + t]; };
  std::vector<std::vector<float>> columns(weak, std::vector<float>(kept));  // sorted sums per stage
  for (int t = 0; t < weak; ++t) {
    for (int r = 0; r < kept; ++r) columns[t][r] = at(r, t);
    std::sort(columns[t].begin(), columns[t].end());
  }
  const auto thresholds = [&](int rank) {
    std::vector<float> out(weak);
    for (int t = 0; t < weak; ++t)
      out[t] = rejects_at(t, o) ? columns[t][rank] : -std::numeric_limits<float>::infinity();
    return out;
  };
  const auto rejected = [&](const std::vector<float>& r) {
    int n = 0;
    for (int i = 0; i < kept; ++i)
      for (int t = 0; t < weak; ++t)
        if (at(i, t) < r[t]) {
          ++n;
          break;
        }
    return n;
  };
  // The largest quantile rank whose thresholds reject at most the budget (monotone in the rank).
  const int budget = static_cast<int>(std::floor(o.loss * kept + 1e-9));
  int lo = 0, hi = kept - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (rejected(thresholds(mid)) <= budget) lo = mid;
    else hi = mid - 1;
  }
  std::vector<float> out = thresholds(lo);
  for (float& v : out) v -= static_cast<float>(o.margin);
  return out;
}

OperatingPoint at_false_positive_rate(std::span<const float> pos, std::span<const float> neg, double fp_rate) {
  require(!pos.empty() && !neg.empty(), "operating point: needs positive and negative scores");
  require(fp_rate >= 0 && fp_rate < 1, "operating point: false-positive rate must be in [0, 1)");
  std::vector<float> n(neg.begin(), neg.end());
  std::sort(n.begin(), n.end(), std::greater<float>());
  // At most `allowed` negatives may be strictly above the threshold: put it at the next one.
  const size_t allowed = static_cast<size_t>(std::floor(fp_rate * static_cast<double>(n.size()) + 1e-9));
  float threshold = n[std::min(allowed, n.size() - 1)];
  if (!std::isfinite(threshold)) threshold = -std::numeric_limits<float>::max();  // all rejected
  OperatingPoint p;
  p.threshold = threshold;
  p.false_positive_rate =
      static_cast<double>(std::count_if(n.begin(), n.end(), [&](float s) { return s > threshold; })) / n.size();
  p.detection_rate =
      static_cast<double>(std::count_if(pos.begin(), pos.end(), [&](float s) { return s > threshold; })) / pos.size();
  return p;
}

}  // namespace vkp::rdsf
