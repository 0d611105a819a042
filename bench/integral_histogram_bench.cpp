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
#include "kernels_cpu/integral_histogram.h"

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

// The stage's result as kernels_cpu's plain references compute it.
std::vector<uint32_t> reference_integral(const DepthFrame& frame, const DepthBinning& binning) {
  const std::vector<float> edges = binning.edges();
  std::vector<uint8_t> bins(depth_bins_bytes(frame.depth_m.size()), DepthBinning::kNoBin);
  for (size_t i = 0; i < frame.depth_m.size(); ++i) bins[i] = cpu::depth_bin_reference(frame.depth_m[i], edges);
  const IntegralHistogramShape shape{frame.width, frame.height, binning.bins};
  std::vector<uint32_t> integral(shape.words());
  cpu::integral_histogram_reference(bins, shape, integral);
  return integral;
}

void BM_IntegralHistogram(benchmark::State& state, const std::string& label, int w, int h) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  const DepthFrame frame = synthetic_depth_frame(w, h, 1);
  DepthHistograms hist(*b->backend, w, h);
  hist.compute(frame);  // warm-up: pipelines, page faults
  if (hist.download_integral() != reference_integral(frame, DepthBinning{}))
    return fail(state, "the integral histogram differs from kernels_cpu's reference");
  double device_ms = 0;
  const auto t0 = Clock::now();
  for (auto _ : state)
    for (const auto& k : hist.compute(frame)) device_ms += k.ms;
  set_rates(state, *b, minimal_bytes(w, h, 25), device_ms, Clock::now() - t0);
}

void BM_CopyBuffer(benchmark::State& state, const std::string& label) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  const size_t bytes = 32u << 20;
  auto src = b->backend->create_buffer(bytes), dst = b->backend->create_buffer(bytes);
  std::vector<uint32_t> data(bytes / 4);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint32_t>(i * 2654435761u);
  b->backend->upload(*src, data.data(), bytes);
  {
    Frame recording = b->backend->begin_frame();
    b->backend->copy_buffer(*src, *dst, bytes);
    recording.submit();
    std::vector<uint32_t> copied(data.size());
    b->backend->download(*dst, copied.data(), bytes);
    if (copied != data) return fail(state, "the copy differs from its source");
  }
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
  // Checked after timing (the loop leaves the last result): the peer must count what we count.
  const std::vector<uint32_t> want = reference_integral(frame, binning);
  const IntegralHistogramShape shape{w, h, binning.bins};
  for (int b = 0; b < binning.bins; ++b)
    for (int y = 0; y <= h; ++y)
      for (int x = 0; x <= w; ++x)
        if (static_cast<uint32_t>(sums[b].at<int32_t>(y, x)) != want[shape.cell_offset(x, y) + b])
          return fail(state, "the OpenCV peer's integral differs from kernels_cpu's reference");
}

struct Size {
  int w, h;
};
constexpr Size kSizes[] = {{176, 144}, {320, 240}, {640, 480}};

const bool registered = [] {
  for (const char* label : {"cpu", "vulkan"}) {
    for (Size s : kSizes)
      add_benchmark("IntegralHistogram/" + std::string(label) + "/" + std::to_string(s.w) + "x" + std::to_string(s.h),
                    [=](benchmark::State& st) { BM_IntegralHistogram(st, label, s.w, s.h); });
    add_benchmark("CopyBuffer/" + std::string(label) + "/32MiB", [=](benchmark::State& st) { BM_CopyBuffer(st, label); });
  }
  for (Size s : kSizes)
    add_benchmark("IntegralHistogram/opencv/" + std::to_string(s.w) + "x" + std::to_string(s.h),
                  [=](benchmark::State& st) { BM_OpenCvIntegralHistogram(st, s.w, s.h); });
  return true;
}();

}  // namespace
}  // namespace vkp::bench
