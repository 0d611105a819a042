// What each stage of the pipeline took, frame by frame: latency percentiles per stage, frames
// per second over the run, and the device's busy fraction from its kernel timestamps.
#pragma once
#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vkp::scheduler {

using Clock = std::chrono::steady_clock;

// Milliseconds from t0 to now.
inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

class StageTelemetry {
 public:
  // Thread-safe: stages on different threads record into one telemetry.
  void record(const std::string& stage, double ms);
  void add_device_ms(double ms);

  // {"frames", "wall_s", "fps", "device_busy" (null without device timestamps),
  //  "stages": {name: {"p50_ms", "p95_ms", "mean_ms", "count"}}}
  nlohmann::json to_json(size_t frames, double wall_s) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<double>> ms_;
  double device_ms_ = 0;
};

// The q-quantile (0..1) of values by linear interpolation between order statistics; 0 if empty.
double quantile(std::vector<double> values, double q);

}  // namespace vkp::scheduler
