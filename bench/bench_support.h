// What every benchmark program shares: the backends under test, named, and each one's copy
// bandwidth, measured once before the benchmarks so kernels can be reported as a fraction of it;
// the registry of benchmarks, so that main can run them all (full runs) or each one's smallest
// case once (--smoke); and the two ways a benchmark ends early, failing the run or not.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "engine/kernels/backend.h"

namespace vkp::bench {

struct BenchBackend {
  std::string label;  // "cpu" or "vulkan"
  std::unique_ptr<Backend> backend;
  double copy_gbps = 0;  // bytes read + written per second by copy_buffer, 1e9 units
};

// The CPU backend, and the Vulkan backend when a device is present.
std::vector<BenchBackend>& backends();
BenchBackend* find_backend(const std::string& label);

// Median wall time of one recorded frame of copy_buffer over `bytes`, in GB/s (read + write).
double measure_copy_gbps(Backend& backend, size_t bytes, int runs);

// How a benchmark is timed in full runs; the smoke run times one iteration, once.
struct Timing {
  int repetitions = 5;
  double min_time = 0.05;   // seconds per repetition; unused when iterations is set
  int64_t iterations = 0;   // a fixed count per repetition, for cases that take seconds on lavapipe
};

// Adds the benchmark `name` = "Family/label/case..." (label: the backend or the peer). Add each
// Family/label's cases smallest first: the smoke run keeps only the first of them.
void add_benchmark(const std::string& name, std::function<void(benchmark::State&)> run, Timing timing = {});

// Hands Google Benchmark what add_benchmark collected: every case (in milliseconds, real time,
// aggregates of the repetitions), or with `smoke` each Family/label's first case for one
// iteration, so that every benchmark runs and checks its output in little time.
void register_benchmarks(bool smoke);

// A message SkipWithError carries when the benchmark could not run here and that is no failure.
inline constexpr const char* kSkipped = "skipped: ";

// Ends the benchmark as an error that fails the run (a wrong output, a backend that must exist).
void fail(benchmark::State& state, const std::string& why);
// Ends the benchmark without failing the run: what it needs is not here (the shared data).
void skip(benchmark::State& state, const std::string& why);
// The backend by label, or nullptr after ending the benchmark: a missing Vulkan device is a
// skip, except in CI (CI set), where it fails the run as it fails the Vulkan tests.
BenchBackend* require_backend(benchmark::State& state, const std::string& label);

}  // namespace vkp::bench
