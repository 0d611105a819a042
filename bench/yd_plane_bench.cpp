// Seed 002's Y-D plane per frame (yd_histogram + scale_adaptive_filter, YdPlaneBuilder::run) on
// each backend, against an OpenCV equivalent of the same result: cv::calcHist over (bin, column)
// with the row-limit mask, then the per-bin filters as cv::scaleAdd (depth taps) and cv::filter2D
// (column taps). OpenCV has no Y-D plane of its own, so the peer is this composition.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "bench_support.h"
#include "engine/stereo/yd_plane.h"

namespace vkp::bench {
namespace {

using Clock = std::chrono::steady_clock;

// The robot-thermal rig at w x h (f = 531.4 px at 640, B = 0.12 m, level, 1.375 m up).
YdParams rig_params(int w, int h) {
  StereoRig rig;
  const double f = 531.4 * w / 640.0;
  rig.left = PinholeCamera(Intrinsics{f, f, (w - 1) / 2.0, (h - 1) / 2.0, w, h});
  rig.baseline_m = 0.12;
  return yd_params_from_rig(rig, std::nullopt);
}

// A room as the rig sees it: the floor below the horizon, a back wall 8 m away above it, and
// three upright 0.5 m x 1.75 m bodies at 2, 3.5 and 5 m. Values round(16 d).
std::vector<uint16_t> synthetic_disparity(const YdParams& p, int w, int h) {
  std::vector<uint16_t> d(static_cast<size_t>(w) * h);
  const double fb = p.k1();
  for (int z = 0; z < h; ++z)
    for (int y = 0; y < w; ++y) {
      const double below = z - p.cy;  // floor: depth = HR fy / (z - cy)
      const double depth = below > 0 ? std::min(8.0, p.rig_height_m() * p.fy / below) : 8.0;
      d[static_cast<size_t>(z) * w + y] = static_cast<uint16_t>(std::lround(16 * fb / depth));
    }
  const double bodies[][2] = {{-0.8, 2.0}, {0.6, 3.5}, {-0.2, 5.0}};  // x, depth (m)
  for (const auto& b : bodies) {
    const int y0 = static_cast<int>(p.fx * (b[0] - 0.25) / b[1] + w / 2.0), y1 = static_cast<int>(p.fx * (b[0] + 0.25) / b[1] + w / 2.0);
    const int z0 = static_cast<int>(p.cy - p.fy * (1.75 - p.rig_height_m()) / b[1]), z1 = static_cast<int>(p.cy + p.fy * p.rig_height_m() / b[1]);
    for (int z = std::max(0, z0); z < std::min(h, z1); ++z)
      for (int y = std::max(0, y0); y < std::min(w, y1); ++y)
        d[static_cast<size_t>(z) * w + y] = static_cast<uint16_t>(std::lround(16 * fb / b[1]));
  }
  return d;
}

// A plane against the CPU backend's (counts exact, Psi-hat within tests/'s 1e-5 relative), and
// what the room's plane must hold: counts, finite non-negative Psi-hat, a peak; empty when it passes.
std::string check_plane(const YdPlane& plane, const std::vector<uint32_t>& histogram, const YdPlane& cpu_plane,
                        const std::vector<uint32_t>& cpu_histogram) {
  if (histogram != cpu_histogram) return "the Y-D histogram differs from the CPU backend's";
  for (size_t i = 0; i < plane.psi_hat.size(); ++i)
    if (!(std::abs(plane.psi_hat[i] - cpu_plane.psi_hat[i]) <= 1e-5f * std::max(1.0f, std::abs(cpu_plane.psi_hat[i]))))
      return "Psi-hat differs from the CPU backend's at cell " + std::to_string(i);
  if (std::accumulate(histogram.begin(), histogram.end(), uint64_t{0}) == 0) return "an empty Y-D histogram";
  float peak = 0;
  for (float v : plane.psi_hat) {
    if (!std::isfinite(v) || v < 0) return "a Psi-hat cell is negative or not finite";
    peak = std::max(peak, v);
  }
  return peak > 0 ? "" : "a flat Psi-hat";
}

void BM_YdPlane(benchmark::State& state, const std::string& label, int w, int h) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  const YdParams params = rig_params(w, h);
  const auto disparity = synthetic_disparity(params, w, h);
  YdPlaneBuilder builder(*b->backend, {w, h}, params, yd_plane_shape(w, 64, 4));
  // Warm-up (pipelines, page faults) and the check of what is timed.
  const YdPlane plane = builder.build(disparity);
  YdPlaneBuilder reference(*find_backend("cpu")->backend, {w, h}, params, yd_plane_shape(w, 64, 4));
  const YdPlane cpu_plane = reference.build(disparity);
  if (const std::string wrong = check_plane(plane, builder.download_histogram(), cpu_plane, reference.download_histogram());
      !wrong.empty())
    return fail(state, wrong);
  double device_ms = 0;
  std::map<std::string, double> per_kernel;
  for (auto _ : state)
    for (const auto& k : builder.run(disparity)) {
      device_ms += k.ms;
      per_kernel[k.kernel] += k.ms;
    }
  const auto frames = static_cast<double>(state.iterations());
  state.counters["device_ms"] = device_ms / frames;
  for (const auto& [kernel, ms] : per_kernel) state.counters[kernel + "_ms"] = ms / frames;
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * w * h);
}

// The same Psi-hat from OpenCV calls, with the same tables.
void BM_OpenCvYdPlane(benchmark::State& state, int w, int h) {
  const YdParams params = rig_params(w, h);
  const YdPlaneShape plane = yd_plane_shape(w, 64, 4);
  const auto disparity = synthetic_disparity(params, w, h);
  const auto limits = yd_row_limits(params, plane);
  const ScaleAdaptiveTaps taps = scale_adaptive_taps(params, plane);
  cv::Mat columns(h, w, CV_16U);
  for (int z = 0; z < h; ++z)
    for (int y = 0; y < w; ++y) columns.at<uint16_t>(z, y) = static_cast<uint16_t>(y);
  cv::Mat bins16(h, w, CV_16U), mask(h, w, CV_8U), hist;
  cv::Mat psi(plane.bins, w, CV_32F), psi_hat(plane.bins, w, CV_32F);
  for (auto _ : state) {
    // Binning and the row-limit mask (eq. 8) in one host pass: OpenCV has no shift for 16-bit
    // images (its integer division rounds).
    for (int z = 0; z < h; ++z) {
      uint16_t* bz = bins16.ptr<uint16_t>(z);
      uint8_t* mz = mask.ptr<uint8_t>(z);
      for (int y = 0; y < w; ++y) {
        const uint16_t v = disparity[static_cast<size_t>(z) * w + y];
        const int b = plane.bin_of_value(v);
        bz[y] = static_cast<uint16_t>(std::min(b, plane.bins));
        mz[y] = v != 0 && b < plane.bins && z >= limits[b] ? 255 : 0;
      }
    }
    const cv::Mat images[] = {bins16, columns};
    const int channels[] = {0, 1}, sizes[] = {plane.bins, w};
    const float bin_range[] = {0, static_cast<float>(plane.bins)}, col_range[] = {0, static_cast<float>(w)};
    const float* ranges[] = {bin_range, col_range};
    cv::calcHist(images, 2, channels, mask, hist, 2, sizes, ranges);
    psi.setTo(0);
    for (int b = 0; b < plane.bins; ++b) {
      const uint32_t* head = &taps.words[b * 4];
      const int lo = static_cast<int32_t>(head[0]), hi = static_cast<int32_t>(head[1]), half = static_cast<int32_t>(head[2]);
      for (int o = std::max(lo, -b); o <= std::min(hi, plane.bins - 1 - b); ++o)
        cv::scaleAdd(hist.row(b + o), taps.depth_weight(b, o), psi.row(b), psi.row(b));
      cv::Mat kernel(1, 2 * half + 1, CV_32F);
      for (int u = -half; u <= half; ++u) kernel.at<float>(0, u + half) = taps.column_weight(b, u);
      cv::Mat out = psi_hat.row(b);
      cv::filter2D(psi.row(b), out, CV_32F, kernel, cv::Point(-1, -1), 0, cv::BORDER_CONSTANT);
    }
    benchmark::DoNotOptimize(psi_hat.data);
  }
  // Checked after timing (the loop leaves the last result): the peer must compute the same plane.
  const YdPlane want = YdPlaneBuilder(*find_backend("cpu")->backend, {w, h}, params, plane).build(disparity);
  for (size_t i = 0; i < want.psi_hat.size(); ++i)
    if (!(std::abs(psi_hat.ptr<float>()[i] - want.psi_hat[i]) <= 1e-3f * std::max(1.0f, want.psi_hat[i])))
      return fail(state, "the OpenCV peer's plane differs from the kernels'");
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * w * h);
}

const bool registered = [] {
  struct Size {
    int w, h;
  };
  for (Size s : {Size{176, 144}, Size{640, 480}}) {
    const std::string size = std::to_string(s.w) + "x" + std::to_string(s.h);
    for (const char* label : {"cpu", "vulkan"})
      add_benchmark("YdPlane/" + std::string(label) + "/" + size,
                    [=](benchmark::State& st) { BM_YdPlane(st, label, s.w, s.h); });
    add_benchmark("YdPlane/opencv/" + size, [=](benchmark::State& st) { BM_OpenCvYdPlane(st, s.w, s.h); });
  }
  return true;
}();

}  // namespace
}  // namespace vkp::bench
