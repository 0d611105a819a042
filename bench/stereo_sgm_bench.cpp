// Semi-global matching of a 640x480 pair on each backend (census, cost, 8-path aggregation,
// selection, left-right check: SgmMatcher::match, uploads and download included) against
// OpenCV's StereoSGBM with the README's settings (block 3, P1 = 24 b^2, P2 = 96 b^2) in the same run.
#include <algorithm>
#include <chrono>
#include <map>
#include <random>

#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "bench_support.h"
#include "engine/stereo/sgm_matcher.h"
#include "engine/stereo/stereo_image.h"

namespace vkp::bench {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kWidth = 640, kHeight = 480;

// Middlebury teddy scaled to 640x480 when the shared data is there (real texture and
// occlusions), else a random texture seen through a disparity ramp.
const StereoPair& bench_pair() {
  static const StereoPair pair = [] {
    const std::string dir = std::string(VKP_SOURCE_DIR) + "/../shared/data/middlebury/teddy/";
    StereoPair p;
    try {
      p = read_stereo_pair(dir + "im2.png", dir + "im6.png");
    } catch (const std::exception&) {
      p = {};
    }
    const ImageShape s{kWidth, kHeight};
    StereoPair out{{s, std::vector<uint8_t>(s.pixels())}, {s, std::vector<uint8_t>(s.pixels())}};
    if (!p.left.pixels.empty()) {
      for (int v = 0; v < 2; ++v) {
        const GrayImage& g = v == 0 ? p.left : p.right;
        const cv::Mat src = as_mat(g);
        cv::Mat dst(kHeight, kWidth, CV_8UC1, (v == 0 ? out.left : out.right).pixels.data());
        cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_LINEAR);
      }
      return out;
    }
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> grey(0, 255);
    std::vector<uint8_t> scene(static_cast<size_t>(kWidth + 64) * kHeight);
    for (auto& v : scene) v = static_cast<uint8_t>(grey(rng));
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const int d = 8 + 40 * x / kWidth;
        out.left.pixels[static_cast<size_t>(y) * kWidth + x] = scene[static_cast<size_t>(y) * (kWidth + 64) + x + 64];
        out.right.pixels[static_cast<size_t>(y) * kWidth + x] =
            scene[static_cast<size_t>(y) * (kWidth + 64) + x + 64 - d];
      }
    return out;
  }();
  return pair;
}

long matched(const cv::Mat& opencv_disparity) { return cv::countNonZero(opencv_disparity >= 0); }

void BM_Sgm(benchmark::State& state, const std::string& label, int disparities, int paths) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  SgmParams params;
  params.disparities = disparities;
  params.paths = paths;
  const StereoPair& pair = bench_pair();
  SgmMatcher matcher(*b->backend, pair.left.shape, params);
  // Warm-up (pipelines, page faults), and a check that what is timed is a real map, the CPU
  // backend's bit for bit.
  const DisparityMap first = matcher.match(pair.left, pair.right);
  const auto matched = std::count_if(first.values.begin(), first.values.end(), [](uint16_t v) { return v != 0; });
  if (matched < static_cast<long>(first.values.size() / 2))
    return fail(state, "fewer than half the pixels matched: not a disparity map worth timing");
  if (label != "cpu" && compute_sgm(*find_backend("cpu")->backend, pair.left, pair.right, params).values != first.values)
    return fail(state, "the map differs from the CPU backend's");
  double device_ms = 0;
  std::map<std::string, double> kernel_ms;  // where the time goes, kernel by kernel
  const auto t0 = Clock::now();
  for (auto _ : state) {
    benchmark::DoNotOptimize(matcher.match(pair.left, pair.right).values.data());
    for (const auto& k : matcher.last_times()) {
      device_ms += k.ms;
      kernel_ms[k.kernel] += k.ms;
    }
  }
  const double frames = static_cast<double>(state.iterations());
  for (const auto& [kernel, ms] : kernel_ms) state.counters[kernel + "_ms"] = ms / frames;
  state.counters["fps"] = frames / std::chrono::duration<double>(Clock::now() - t0).count();
  state.counters["device_ms"] = device_ms / frames;
  state.counters["device_MiB"] = static_cast<double>(matcher.device_bytes()) / (1 << 20);
  state.SetItemsProcessed(static_cast<int64_t>(frames * kWidth * kHeight * disparities));  // pixel-disparities
}

void BM_OpenCvSgbm(benchmark::State& state, int disparities) {
  const StereoPair& pair = bench_pair();
  const cv::Mat left = as_mat(pair.left), right = as_mat(pair.right);
  const int block = 3;
  auto sgbm = cv::StereoSGBM::create(0, disparities, block, 24 * block * block, 96 * block * block);
  cv::Mat disp;
  sgbm->compute(left, right, disp);
  if (2 * matched(disp) < disp.rows * disp.cols) return fail(state, "OpenCV's SGBM matched fewer than half the pixels");
  const auto t0 = Clock::now();
  for (auto _ : state) {
    sgbm->compute(left, right, disp);
    benchmark::DoNotOptimize(disp.data);
  }
  state.counters["fps"] =
      static_cast<double>(state.iterations()) / std::chrono::duration<double>(Clock::now() - t0).count();
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kWidth * kHeight * disparities);
}

const bool registered = [] {
  for (int d : {64, 128}) {
    const std::string size = "640x480/d" + std::to_string(d);
    for (const char* label : {"cpu", "vulkan"})
      for (int paths : {4, 8})
        add_benchmark("StereoSgm/" + std::string(label) + "/" + size + "/paths" + std::to_string(paths),
                      [=](benchmark::State& st) { BM_Sgm(st, label, d, paths); });
    add_benchmark("StereoSgm/opencv_sgbm/" + size, [=](benchmark::State& st) { BM_OpenCvSgbm(st, d); });
  }
  return true;
}();

}  // namespace
}  // namespace vkp::bench
