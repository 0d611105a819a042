// Medians and percentiles of repeated timings, as every --repeat and benchmark reports them.
#pragma once
#include <vector>

#include <vkpeople/detections.hpp>

namespace vkp {

TimingStats timing_stats(std::vector<double> samples_ms);

}  // namespace vkp
