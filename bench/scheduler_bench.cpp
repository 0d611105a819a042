// The scheduler over a short simulated office sequence (Kinect, 640x480, 12 frames): one stream
// and two streams of it side by side on one device, with 1 frame in flight (no overlap of host
// and device work: the plain detect-then-track loop, the baseline) and 2. Counters: frames of
// all streams per second, time steps per second, and the device's busy fraction (its kernels'
// device time over wall time; above 1 where two streams' submissions run at once).
#include <filesystem>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "host/model_paths.h"
#include "host/scheduler/scheduler.h"
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"

namespace vkp::bench {
namespace {

const std::string& office() {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("vkpeople-bench-office-" + std::to_string(getpid()));
    sim::write_dataset(sim::make_scenario("office", 7, 12), d.string(), {});
    return d.string();
  }();
  return dir;
}

void BM_Scheduler(benchmark::State& state, const std::string& label, int streams, int in_flight) {
  if (!require_backend(state, label)) return;
  scheduler::SchedulerOptions o;
  o.in_flight = in_flight;
  const BackendKind kind = label == "cpu" ? BackendKind::Cpu : BackendKind::Vulkan;
  o.make_backend = [kind] { return create_backend(kind).backend; };
  o.detector.model_path = default_model_path("rdsf.json");
  const std::vector<scheduler::StreamSpec> specs(static_cast<size_t>(streams), scheduler::StreamSpec{office()});
  double frames = 0, steps = 0, wall = 0, busy = 0;
  for (auto _ : state) {
    const scheduler::RunResult r = scheduler::run_streams(specs, o);
    frames += r.telemetry["frames"].get<double>();
    steps += r.telemetry["steps"].get<double>();
    wall += r.telemetry["wall_s"].get<double>();
    busy += r.telemetry["device_busy"].is_null() ? 0.0 : r.telemetry["device_busy"].get<double>();
    if (r.tracks.frames.size() != 12) return fail(state, "the scheduler lost frames");
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["fps"] = frames / wall;
  state.counters["steps_per_s"] = steps / wall;
  state.counters["device_busy"] = busy / n;
}

const bool registered = [] {
  for (const char* label : {"cpu", "vulkan"})
    for (int streams : {1, 2})
      for (int in_flight : {1, 2})
        add_benchmark("Scheduler/" + std::string(label) + "/streams_" + std::to_string(streams) + "/in_flight_" +
                          std::to_string(in_flight),
                      [=](benchmark::State& st) { BM_Scheduler(st, label, streams, in_flight); },
                      Timing{3, 0, 1});
  return true;
}();

}  // namespace
}  // namespace vkp::bench
