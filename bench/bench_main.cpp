// vkpeople_bench: Google Benchmark over the kernels and pipelines, on every backend at once,
// with the device named in the context and a peer (OpenCV) in the same run.
#include <chrono>
#include <iostream>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "engine/core/error.h"
#include "engine/core/timing_stats.h"
#include "host/backend_factory.h"

namespace vkp::bench {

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

}  // namespace vkp::bench

int main(int argc, char** argv) {
  using namespace vkp;
  constexpr size_t kCopyBytes = 32u << 20;
  auto& list = bench::backends();
  list.push_back({"cpu", make_backend({"cpu", std::nullopt, false}), 0});
  try {
    list.push_back({"vulkan", make_backend({"vulkan", std::nullopt, false}), 0});
  } catch (const Error& e) {
    std::cerr << "vkpeople_bench: no Vulkan device (" << e.what() << "); benchmarking the CPU backend only\n";
  }
  for (auto& b : list) {
    b.copy_gbps = bench::measure_copy_gbps(*b.backend, kCopyBytes, 15);
    benchmark::AddCustomContext(b.label + "_device", b.backend->device().description);
    benchmark::AddCustomContext(b.label + "_copy_GBps", std::to_string(b.copy_gbps));
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  list.clear();
  return 0;
}
