#include "engine/core/timing_stats.h"

#include <algorithm>
#include <cmath>

namespace vkp {

TimingStats timing_stats(std::vector<double> s) {
  TimingStats t;
  t.runs = static_cast<int>(s.size());
  if (s.empty()) return t;
  std::sort(s.begin(), s.end());
  const size_t n = s.size();
  t.median = n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
  // Nearest-rank percentile: the smallest sample with at least 90% of samples at or below it.
  t.p90 = s[static_cast<size_t>(std::ceil(0.9 * static_cast<double>(n))) - 1];
  return t;
}

}  // namespace vkp
