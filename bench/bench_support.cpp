#include "bench_support.h"

#include <chrono>
#include <cstdlib>
#include <set>

#include "engine/core/timing_stats.h"

namespace vkp::bench {

namespace {

struct Entry {
  std::string name;
  std::function<void(benchmark::State&)> run;
  Timing timing;
};

std::vector<Entry>& registry() {
  static std::vector<Entry> entries;
  return entries;
}

// "Family/label" of "Family/label/case...".
std::string group_of(const std::string& name) {
  const size_t first = name.find('/');
  const size_t second = first == std::string::npos ? first : name.find('/', first + 1);
  return name.substr(0, second);
}

}  // namespace

std::vector<BenchBackend>& backends() {
  static std::vector<BenchBackend> list;
  return list;
}

BenchBackend* find_backend(const std::string& label) {
  for (auto& b : backends())
    if (b.label == label) return &b;
  return nullptr;
}

double measure_copy_gbps(Backend& backend, size_t bytes, int runs) {
  auto src = backend.create_buffer(bytes), dst = backend.create_buffer(bytes);
  std::vector<uint32_t> data(bytes / 4, 0x01020304u);
  backend.upload(*src, data.data(), bytes);
  std::vector<double> ms;
  for (int i = 0; i < runs + 1; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    Frame recording = backend.begin_frame();
    backend.copy_buffer(*src, *dst, bytes);
    recording.submit();
    const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (i > 0) ms.push_back(t);  // the first run pays for pipeline creation and page faults
  }
  return 2.0 * static_cast<double>(bytes) / (timing_stats(ms).median * 1e6);
}

void add_benchmark(const std::string& name, std::function<void(benchmark::State&)> run, Timing timing) {
  registry().push_back({name, std::move(run), timing});
}

void register_benchmarks(bool smoke) {
  std::set<std::string> groups;
  for (const Entry& e : registry()) {
    if (smoke && !groups.insert(group_of(e.name)).second) continue;
    auto* b = benchmark::RegisterBenchmark(e.name.c_str(), e.run)->Unit(benchmark::kMillisecond)->UseRealTime();
    if (smoke) {
      b->Iterations(1)->Repetitions(1);
      continue;
    }
    b->Repetitions(e.timing.repetitions)->ReportAggregatesOnly(true);
    if (e.timing.iterations > 0)
      b->Iterations(e.timing.iterations);
    else
      b->MinTime(e.timing.min_time);
  }
}

void fail(benchmark::State& state, const std::string& why) { state.SkipWithError(why.c_str()); }

void skip(benchmark::State& state, const std::string& why) { state.SkipWithError((kSkipped + why).c_str()); }

BenchBackend* require_backend(benchmark::State& state, const std::string& label) {
  BenchBackend* b = find_backend(label);
  if (b != nullptr) return b;
  const std::string why = "no " + label + " backend (no device)";
  if (std::getenv("CI") != nullptr)
    fail(state, why + " in CI");
  else
    skip(state, why);
  return nullptr;
}

}  // namespace vkp::bench
