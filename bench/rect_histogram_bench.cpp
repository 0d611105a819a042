// Rectangle queries on both backends, and the layout question behind them: the same queries
// on a bin-interleaved integral (what vkpeople uses) and on a planar one (one image per bin).
#include <random>
#include <span>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "sim/synthetic_depth.h"
#include "kernels_cpu/depth_quantize.h"
#include "kernels_cpu/integral_histogram.h"
#include "kernels_cpu/rect_histogram.h"

namespace vkp::bench {
namespace {

constexpr int kW = 640, kH = 480, kBins = 25, kRects = 20000;

struct Data {
  IntegralHistogramShape shape{kW, kH, kBins};
  std::vector<uint32_t> interleaved, planar;
  std::vector<PixelRect> rects;
  Data() {
    const DepthFrame f = synthetic_depth_frame(kW, kH, 1);
    std::vector<uint8_t> bins(depth_bins_bytes(f.depth_m.size()));
    cpu::depth_quantize(f.depth_m, DepthBinning{}, bins);
    interleaved.resize(shape.words());
    cpu::integral_histogram(bins, shape, interleaved);
    planar.resize(shape.words());
    const size_t cells = shape.cells();
    for (size_t c = 0; c < cells; ++c)
      for (int b = 0; b < kBins; ++b) planar[b * cells + c] = interleaved[c * kBins + b];
    // Squares of RDSF-like sizes (8-80 px) anywhere in the image.
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> side(8, 80), x(0, kW - 81), y(0, kH - 81);
    rects.resize(kRects);
    for (auto& r : rects) {
      const int s = side(rng), x0 = x(rng), y0 = y(rng);
      r = {x0, y0, x0 + s, y0 + s};
    }
  }
};

const Data& data() {
  static const Data d;
  return d;
}

// The queries' counts as the engine's host view reads them, corner by corner: what every
// layout and backend must give.
const std::vector<uint32_t>& expected_counts() {
  static const std::vector<uint32_t> counts = [] {
    const Data& d = data();
    const IntegralHistogramView view(d.shape, d.interleaved);
    std::vector<uint32_t> c(static_cast<size_t>(kRects) * kBins);
    for (size_t r = 0; r < d.rects.size(); ++r) view.rect_counts(d.rects[r], std::span<uint32_t>(c).subspan(r * kBins, kBins));
    return c;
  }();
  return counts;
}

void BM_RectQueryInterleaved(benchmark::State& state) {
  const Data& d = data();
  std::vector<uint32_t> counts(static_cast<size_t>(kRects) * kBins);
  for (auto _ : state) {
    cpu::rect_histogram(d.interleaved, d.shape, d.rects, counts);
    benchmark::DoNotOptimize(counts.data());
  }
  state.SetItemsProcessed(state.iterations() * kRects);
  if (counts != expected_counts()) fail(state, "interleaved counts differ from the host view's");
}

void BM_RectQueryPlanar(benchmark::State& state) {
  const Data& d = data();
  const size_t cells = d.shape.cells(), row = d.shape.row_cells();
  std::vector<uint32_t> counts(static_cast<size_t>(kRects) * kBins);
  for (auto _ : state) {
    for (size_t r = 0; r < d.rects.size(); ++r) {
      const PixelRect& q = d.rects[r];
      const size_t a = q.y0 * row + q.x0, b = q.y0 * row + q.x1, c = q.y1 * row + q.x0, e = q.y1 * row + q.x1;
      for (int k = 0; k < kBins; ++k) {
        const uint32_t* p = d.planar.data() + k * cells;
        counts[r * kBins + k] = p[e] - p[b] - p[c] + p[a];
      }
    }
    benchmark::DoNotOptimize(counts.data());
  }
  state.SetItemsProcessed(state.iterations() * kRects);
  if (counts != expected_counts()) fail(state, "planar counts differ from the host view's");
}

void BM_RectHistogramBackend(benchmark::State& state, const std::string& label) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  const Data& d = data();
  Backend& be = *b->backend;
  auto integral = be.create_buffer(d.shape.bytes());
  auto rects = be.create_buffer(d.rects.size() * sizeof(PixelRect));
  auto counts = be.create_buffer(d.rects.size() * kBins * sizeof(uint32_t));
  be.upload(*integral, d.interleaved.data(), d.shape.bytes());
  be.upload(*rects, d.rects.data(), d.rects.size() * sizeof(PixelRect));
  {
    Frame recording = be.begin_frame();
    be.rect_histogram(*integral, d.shape, *rects, kRects, *counts);
    recording.submit();
    std::vector<uint32_t> got(expected_counts().size());
    be.download(*counts, got.data(), got.size() * sizeof(uint32_t));
    if (got != expected_counts()) return fail(state, "rect_histogram's counts differ from the host view's");
  }
  double device_ms = 0;
  for (auto _ : state) {
    Frame recording = be.begin_frame();
    be.rect_histogram(*integral, d.shape, *rects, kRects, *counts);
    for (const auto& k : recording.submit()) device_ms += k.ms;
  }
  state.SetItemsProcessed(state.iterations() * kRects);
  state.counters["device_ms"] = device_ms / static_cast<double>(state.iterations());
}

const bool registered = [] {
  add_benchmark("RectQueryLayout/interleaved/20000rects", BM_RectQueryInterleaved);
  add_benchmark("RectQueryLayout/planar/20000rects", BM_RectQueryPlanar);
  for (const char* label : {"cpu", "vulkan"})
    add_benchmark("RectHistogram/" + std::string(label) + "/20000rects",
                  [=](benchmark::State& st) { BM_RectHistogramBackend(st, label); });
  return true;
}();

}  // namespace
}  // namespace vkp::bench
