// Medians and percentiles of repeated timings, as every --repeat and benchmark reports them.
#pragma once
#include <vector>

namespace vkp {

struct TimingStats {
  double median = 0;
  double p90 = 0;
  int runs = 0;
};

TimingStats timing_stats(std::vector<double> samples_ms);

}  // namespace vkp
