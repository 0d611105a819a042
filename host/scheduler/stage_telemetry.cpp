#include "host/scheduler/stage_telemetry.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vkp::scheduler {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

void StageTelemetry::record(const std::string& stage, double ms) {
  std::lock_guard lock(mutex_);
  ms_[stage].push_back(ms);
}

void StageTelemetry::add_device_ms(double ms) {
  std::lock_guard lock(mutex_);
  device_ms_ += ms;
}

nlohmann::json StageTelemetry::to_json(size_t frames, double wall_s) const {
  std::lock_guard lock(mutex_);
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [name, ms] : ms_)
    stages[name] = {{"p50_ms", quantile(ms, 0.5)},
                    {"p95_ms", quantile(ms, 0.95)},
                    {"mean_ms", std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size())},
                    {"count", ms.size()}};
  return {{"frames", frames},
          {"wall_s", wall_s},
          {"fps", wall_s > 0 ? static_cast<double>(frames) / wall_s : 0.0},
          {"device_busy", device_ms_ > 0 && wall_s > 0 ? nlohmann::json(device_ms_ / (1000 * wall_s)) : nlohmann::json(nullptr)},
          {"stages", stages}};
}

}  // namespace vkp::scheduler
