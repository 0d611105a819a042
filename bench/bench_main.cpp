// vkpeople_bench: Google Benchmark over the kernels and pipelines, on every backend at once,
// with the device named in the context and a peer (OpenCV) in the same run.
//
//   vkpeople_bench [Google Benchmark flags]   every benchmark, timed (docs/benchmarks.md)
//   vkpeople_bench --smoke [flags]            each benchmark's smallest case, one iteration
//
// Every benchmark checks its output once, outside the timed loop, and ends with SkipWithError
// when it is wrong; the exit status is non-zero when any benchmark ended so, other than one
// skipped because what it needs is absent here (bench_support.h: kSkipped).
#include <unistd.h>

#include <cstring>
#include <iostream>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "engine/core/error.h"
#include "host/backend_factory.h"

namespace {

// Reports through the reporter --benchmark_format asks for and counts the runs that errored.
class ErrorCountingReporter : public benchmark::BenchmarkReporter {
 public:
  explicit ErrorCountingReporter(std::unique_ptr<benchmark::BenchmarkReporter> inner) : inner_(std::move(inner)) {}

  bool ReportContext(const Context& context) override {
    inner_->SetOutputStream(&GetOutputStream());
    inner_->SetErrorStream(&GetErrorStream());
    return inner_->ReportContext(context);
  }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.error_occurred && r.error_message.rfind(vkp::bench::kSkipped, 0) != 0)
        failed_.push_back(r.benchmark_name() + ": " + r.error_message);
    inner_->ReportRuns(runs);
  }
  void Finalize() override { inner_->Finalize(); }

  const std::vector<std::string>& failed() const { return failed_; }

 private:
  std::unique_ptr<benchmark::BenchmarkReporter> inner_;
  std::vector<std::string> failed_;
};

std::unique_ptr<benchmark::BenchmarkReporter> display_reporter(const std::string& format) {
  if (format == "json") return std::make_unique<benchmark::JSONReporter>();
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  if (format == "csv") return std::make_unique<benchmark::CSVReporter>();
#pragma GCC diagnostic pop
  return std::make_unique<benchmark::ConsoleReporter>(isatty(STDOUT_FILENO) ? benchmark::ConsoleReporter::OO_Color
                                                                             : benchmark::ConsoleReporter::OO_None);
}

// Removes `flag` from argv; whether it was there.
bool take_flag(int& argc, char** argv, const char* flag) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], flag) == 0) {
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      return true;
    }
  return false;
}

// The value of --name=value, or "" (Google Benchmark parses it again; this only peeks).
std::string flag_value(int argc, char** argv, const std::string& name) {
  const std::string prefix = "--" + name + "=";
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]).rfind(prefix, 0) == 0) return argv[i] + prefix.size();
  return "";
}

bool has_flag(int argc, char** argv, const std::string& name) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--" + name || a == "--" + name + "=true") return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vkp;
  const bool smoke = take_flag(argc, argv, "--smoke");
  const bool listing = has_flag(argc, argv, "benchmark_list_tests");
  auto& list = bench::backends();
  list.push_back({"cpu", make_backend({"cpu", std::nullopt, false}), 0});
  // The whole detector's benchmark compares pool sizes (bench/rdsf_detector_bench.cpp).
  list.push_back({"cpu_1_thread", make_backend({"cpu", std::nullopt, false, 1}), 0});
  list.push_back({"cpu_2_threads", make_backend({"cpu", std::nullopt, false, 2}), 0});
  try {
    list.push_back({"vulkan", make_backend({"vulkan", std::nullopt, false}), 0});
  } catch (const Error& e) {
    std::cerr << "vkpeople_bench: no Vulkan device (" << e.what() << "); benchmarking the CPU backend only\n";
  }
  // The smoke run reports no bandwidth worth the full 32 MiB x 15 measurement.
  const size_t copy_bytes = smoke ? (1u << 20) : (32u << 20);
  for (auto& b : list) {
    if (!listing) b.copy_gbps = bench::measure_copy_gbps(*b.backend, copy_bytes, smoke ? 2 : 15);
    benchmark::AddCustomContext(b.label + "_device", b.backend->device().description);
    benchmark::AddCustomContext(b.label + "_copy_GBps", std::to_string(b.copy_gbps));
  }
  const std::string format = flag_value(argc, argv, "benchmark_format");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  bench::register_benchmarks(smoke);
  ErrorCountingReporter reporter(display_reporter(format));
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  list.clear();
  if (!reporter.failed().empty()) {
    std::cerr << "vkpeople_bench: " << reporter.failed().size() << " benchmark(s) failed:\n";
    for (const std::string& f : reporter.failed()) std::cerr << "  " << f << "\n";
    return 1;
  }
  return 0;
}
