// depth_quantize + integral_histogram per frame on each backend, against OpenCV doing the same
// (one compare + cv::integral per bin, planar), and copy_buffer as the bandwidth yardstick.
#include <chrono>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "bench_support.h"
#include "engine/histograms/depth_histograms.h"
#include "sim/synthetic_depth.h"
#include "kernels_cpu/depth_quantize.h"

namespace vkp::bench {
namespace {

// The least traffic the stage needs: read the depth once, write the integral once.
double minimal_bytes(int w, int h, int bins) {
  return 4.0 * w * h + 4.0 * bins * (w + 1.0) * (h + 1.0);
}

using Clock = std::chrono::steady_clock;

// Wall time per frame is what the benchmark reports (UseRealTime); device_ms is the kernels'
// own time from timestamps (Vulkan) or the host clock (CPU).
void set_rates(benchmark::State& state, const BenchBackend& b, double bytes_per_frame, double device_ms,
               Clock::duration wall) {
  const double frames = static_cast<double>(state.iterations());
  const double seconds = std::chrono::duration<double>(wall).count();
  state.SetBytesProcessed(static_cast<int64_t>(bytes_per_frame * frames));
  state.counters["fps"] = frames / seconds;
  state.counters["device_ms"] = device_ms / frames;
  // Fraction of copy_buffer's bandwidth that the kernel's minimal traffic reaches.
  state.counters["frac_of_copy"] = bytes_per_frame * frames / seconds / (b.copy_gbps * 1e9);
}

void BM_IntegralHistogram(benchmark::State& state, const std::string& label, int w, int h) {
  BenchBackend* b = find_backend(label);
  if (b == nullptr) {
    state.SkipWithError("backend not available");
    return;
  }
  const DepthFrame frame = synthetic_depth_frame(w, h, 1);
  DepthHistograms hist(*b->backend, w, h);
  hist.compute(frame);  // warm-up: pipelines, page faults
  double device_ms = 0;
  const auto t0 = Clock::now();
  for (auto _ : state)
    for (const auto& k : hist.compute(frame)) device_ms += k.ms;
  set_rates(state, *b, minimal_bytes(w, h, 25), device_ms, Clock::now() - t0);
}

void BM_CopyBuffer(benchmark::State& state, const std::string& label) {
  BenchBackend* b = find_backend(label);
  if (b == nullptr) {
    state.SkipWithError("backend not available");
    return;
  }
  const size_t bytes = 32u << 20;
  auto src = b->backend->create_buffer(bytes), dst = b->backend->create_buffer(bytes);
  std::vector<uint32_t> data(bytes / 4, 7u);
  b->backend->upload(*src, data.data(), bytes);
  double device_ms = 0;
  const auto t0 = Clock::now();
  for (auto _ : state) {
    Frame recording = b->backend->begin_frame();
    b->backend->copy_buffer(*src, *dst, bytes);
    for (const auto& k : recording.submit()) device_ms += k.ms;
  }
  set_rates(state, *b, 2.0 * bytes, device_ms, Clock::now() - t0);
}

// The peer: what a pile of OpenCV calls does for the same result (planar, one integral per bin).
void BM_OpenCvIntegralHistogram(benchmark::State& state, int w, int h) {
  BenchBackend* cpu = find_backend("cpu");  // its copy bandwidth is the yardstick for host code
  const DepthFrame frame = synthetic_depth_frame(w, h, 1);
  const DepthBinning binning;
  cv::Mat bins(h, w, CV_8U);
  std::vector<cv::Mat> sums(binning.bins);
  cv::Mat mask;
  const auto t0 = Clock::now();
  for (auto _ : state) {
    cpu::depth_quantize(frame.depth_m, binning, std::span<uint8_t>(bins.data, bins.total()));
    for (int b = 0; b < binning.bins; ++b) {
      cv::compare(bins, b, mask, cv::CMP_EQ);
      cv::integral(mask / 255, sums[b], CV_32S);
    }
    benchmark::DoNotOptimize(sums[0].data);
  }
  set_rates(state, *cpu, minimal_bytes(w, h, 25), 0.0, Clock::now() - t0);
}

struct Size {
  int w, h;
};
constexpr Size kSizes[] = {{176, 144}, {320, 240}, {640, 480}};

const bool registered = [] {
  for (const char* label : {"cpu", "vulkan"}) {
    for (Size s : kSizes)
      benchmark::RegisterBenchmark(("IntegralHistogram/" + std::string(label) + "/" + std::to_string(s.w) + "x" +
                                    std::to_string(s.h)).c_str(),
                                   BM_IntegralHistogram, std::string(label), s.w, s.h)
          ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.05)->UseRealTime();
    benchmark::RegisterBenchmark(("CopyBuffer/" + std::string(label) + "/32MiB").c_str(), BM_CopyBuffer,
                                 std::string(label))
        ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.05)->UseRealTime();
  }
  for (Size s : kSizes)
    benchmark::RegisterBenchmark(("IntegralHistogram/opencv/" + std::to_string(s.w) + "x" + std::to_string(s.h)).c_str(),
                                 BM_OpenCvIntegralHistogram, s.w, s.h)
        ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.05)->UseRealTime();
  return true;
}();

}  // namespace
}  // namespace vkp::bench
