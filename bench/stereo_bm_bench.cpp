// Block matching at 640x480 (Teddy resized, so the disparities are real) with 64 and 128
// disparities: full frame and foreground-only at 5%, 20% and 50% of the pixels, on each
// backend, with OpenCV's StereoBM on the same pair and the same window in the same run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench_support.h"
#include "engine/stereo/block_matcher.h"

namespace vkp::bench {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kWidth = 640, kHeight = 480;

cv::Mat teddy_view(const char* file) {
  const std::string path = std::string(VKP_SOURCE_DIR) + "/../shared/data/middlebury/teddy/" + file;
  cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (img.empty()) return {};
  cv::Mat out;
  cv::resize(img, out, cv::Size(kWidth, kHeight), 0, 0, cv::INTER_LINEAR);
  return out;
}

struct Pair {
  cv::Mat left, right;
  GrayImage gl, gr;
};

const Pair* teddy_640() {
  static const Pair pair = [] {
    Pair p{teddy_view("im2.png"), teddy_view("im6.png"), {}, {}};
    if (!p.left.empty() && !p.right.empty()) {
      p.gl = to_gray_image(p.left);
      p.gr = to_gray_image(p.right);
    }
    return p;
  }();
  return pair.left.empty() ? nullptr : &pair;
}

// Person-sized upright ellipses (60 x 170 px) at seeded positions until `fraction` of the
// frame is foreground: compact blobs, as a background model gives.
GrayImage foreground_mask(double fraction) {
  GrayImage m{{kWidth, kHeight}, std::vector<uint8_t>(static_cast<size_t>(kWidth) * kHeight, 0)};
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> xs(30, kWidth - 30), ys(85, kHeight - 85);
  size_t on = 0;
  while (static_cast<double>(on) < fraction * kWidth * kHeight) {
    const int cx = xs(rng), cy = ys(rng);
    for (int y = cy - 85; y <= cy + 85; ++y)
      for (int x = cx - 30; x <= cx + 30; ++x) {
        const double u = (x - cx) / 30.0, v = (y - cy) / 85.0;
        uint8_t& px = m.pixels[static_cast<size_t>(y) * kWidth + x];
        if (u * u + v * v <= 1.0 && px == 0 && static_cast<double>(on) < fraction * kWidth * kHeight) {
          px = 255;
          ++on;
        }
      }
  }
  return m;
}

// The map against the CPU backend's, bit for bit, and what any map of Teddy must be: mostly
// matched in the foreground (or the whole frame), nothing outside it; empty when it passes.
std::string check_map(const DisparityMap& d, const DisparityMap& cpu, const GrayImage* mask) {
  if (d.values != cpu.values) return "the map differs from the CPU backend's";
  size_t inside = 0, on = 0, outside = 0;
  for (size_t i = 0; i < d.values.size(); ++i) {
    const bool fg = mask == nullptr || mask->pixels[i] != 0;
    inside += fg;
    on += fg && d.values[i] != 0;
    outside += !fg && d.values[i] != 0;
  }
  if (outside > 0) return std::to_string(outside) + " disparities outside the mask";
  if (2 * on < inside) return "fewer than half the pixels matched";
  return "";
}

void BM_BlockMatch(benchmark::State& state, const std::string& label, int disparities, double fraction) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  const Pair* pair = teddy_640();
  if (pair == nullptr) return skip(state, "shared/data/middlebury/teddy not found");
  const GrayImage mask = foreground_mask(fraction);
  const BlockMatchParams params = default_block_match_params({kWidth, kHeight}, disparities);
  BlockMatcher matcher(*b->backend, params, false);
  const GrayImage* m = fraction > 0 ? &mask : nullptr;
  const DisparityMap first = matcher.compute(pair->gl, pair->gr, m);  // warm-up: pipelines, page faults
  const DisparityMap cpu = BlockMatcher(*find_backend("cpu")->backend, params, false).compute(pair->gl, pair->gr, m);
  if (const std::string wrong = check_map(first, cpu, m); !wrong.empty()) return fail(state, wrong);
  double device_ms = 0;
  const auto t0 = Clock::now();
  for (auto _ : state) {
    benchmark::DoNotOptimize(matcher.compute(pair->gl, pair->gr, m).values.data());
    device_ms += matcher.last_device_ms();
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["device_ms"] = device_ms / frames;
  state.counters["fps"] = frames / std::chrono::duration<double>(Clock::now() - t0).count();
  state.SetItemsProcessed(static_cast<int64_t>(frames * kWidth * kHeight * disparities));
  state.SetLabel(b->backend->device().description);
}

// The peer: OpenCV's StereoBM (its own threads) with our window size, on the same pair.
void BM_OpenCvStereoBM(benchmark::State& state, int disparities) {
  const Pair* pair = teddy_640();
  if (pair == nullptr) return skip(state, "shared/data/middlebury/teddy not found");
  const auto bm = cv::StereoBM::create(disparities, default_block_match_params({kWidth, kHeight}, 64).block);
  cv::Mat disp;
  bm->compute(pair->left, pair->right, disp);
  if (2 * cv::countNonZero(disp >= 0) < disp.rows * disp.cols)
    return fail(state, "OpenCV's StereoBM matched fewer than half the pixels");
  for (auto _ : state) {
    bm->compute(pair->left, pair->right, disp);
    benchmark::DoNotOptimize(disp.data);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kWidth * kHeight * disparities);
  state.SetLabel("opencv " + std::string(CV_VERSION) + ", " + std::to_string(cv::getNumThreads()) + " threads");
}

const bool registered = [] {
  for (int d : {64, 128}) {
    const std::string ds = std::to_string(d);
    for (const char* label : {"cpu", "vulkan"})
      for (double f : {0.0, 0.05, 0.20, 0.50}) {
        const std::string mode = f == 0 ? "full" : "fg" + std::to_string(static_cast<int>(std::lround(f * 100)));
        // A frame takes seconds on lavapipe: one iteration per repetition there keeps a run in minutes.
        const Timing timing = std::string(label) == "vulkan" ? Timing{3, 0, 1} : Timing{};
        add_benchmark("StereoBM/" + std::string(label) + "/640x480/d" + ds + "/" + mode,
                      [=](benchmark::State& st) { BM_BlockMatch(st, label, d, f); }, timing);
      }
    add_benchmark("StereoBM/opencv/640x480/d" + ds + "/full", [=](benchmark::State& st) { BM_OpenCvStereoBM(st, d); });
  }
  return true;
}();

}  // namespace
}  // namespace vkp::bench
