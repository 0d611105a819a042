// Background subtraction per 640x480 grey view: classify + clean (the defaults: despeckle,
// closing 3x3, small blobs) + update, on each backend (BackgroundModel record/finish), against
// OpenCV's BackgroundSubtractorMOG2 (apply, shadow detection on) in the same run, alone and
// followed by a 3x3 closing (OpenCV has no despeckle; the closing is the like-for-like part).
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <random>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/background_segm.hpp>

#include "bench_support.h"
#include "engine/background/background_model.h"

namespace vkp::bench {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kW = 640, kH = 480, kFrames = 8;

// The people of frame k: three bright boxes.
cv::Rect person(int p, size_t k) { return cv::Rect(60 + 150 * p + 8 * static_cast<int>(k), 100 + 40 * p, 50, 140); }

// A textured background and frames with three bright "people" moving over it, with noise
// sigma 2: the model does the work of a real sequence (some foreground, mostly background).
struct Sequence {
  cv::Mat background;
  std::vector<cv::Mat> frames;
};

const Sequence& sequence() {
  static const Sequence s = [] {
    Sequence q;
    q.background.create(kH, kW, CV_8UC1);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        q.background.at<uint8_t>(y, x) =
            cv::saturate_cast<uint8_t>(120 + 40 * std::sin(0.21 * x + 0.07 * y) + 30 * std::sin(0.13 * y - 0.05 * x));
    std::mt19937_64 rng(1);
    std::normal_distribution<double> noise(0, 2);
    for (int k = 0; k < kFrames; ++k) {
      cv::Mat f = q.background.clone();
      for (int p = 0; p < 3; ++p) f(person(p, k)).setTo(210 - 30 * p);
      for (int i = 0; i < kW * kH; ++i)
        f.data[i] = cv::saturate_cast<uint8_t>(f.data[i] + noise(rng));
      q.frames.push_back(f);
    }
    return q;
  }();
  return s;
}

// A mask of frame k against where the people are: most of them foreground, little else; empty
// when it passes.
std::string check_mask(const cv::Mat& foreground, size_t k, double inside_min, double outside_max) {
  cv::Mat people = cv::Mat::zeros(kH, kW, CV_8UC1);
  for (int p = 0; p < 3; ++p) people(person(p, k)).setTo(255);
  const double on = cv::countNonZero(foreground & people), off = cv::countNonZero(foreground & ~people);
  const double inside = on / cv::countNonZero(people), outside = off / (kW * kH - cv::countNonZero(people));
  if (inside < inside_min || outside > outside_max)
    return "the mask holds " + std::to_string(inside) + " of the people and " + std::to_string(outside) +
           " of the rest";
  return "";
}

void BM_Background(benchmark::State& state, const std::string& label) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  const Sequence& s = sequence();
  BackgroundModel model(*b->backend, {kW, kH}, 1);
  model.learn(s.background);
  const BackgroundMasks first = model.apply(s.frames[0]);  // warm-up: pipelines, page faults
  BackgroundModel reference(*find_backend("cpu")->backend, {kW, kH}, 1);
  reference.learn(s.background);
  if (cv::countNonZero(first.foreground != reference.apply(s.frames[0]).foreground) != 0 ||
      model.state() != reference.state())
    return fail(state, "mask or state differs from the CPU backend's");
  if (const std::string wrong = check_mask(first.foreground, 0, 0.75, 0.01); !wrong.empty()) return fail(state, wrong);
  double device_ms = 0;
  std::map<std::string, double> per_kernel;  // device ms per kernel name, summed over the run
  size_t k = 0;
  for (auto _ : state) {
    const cv::Mat& f = s.frames[k++ % kFrames];
    model.check_image(f);
    Frame recording = b->backend->begin_frame();
    model.record(f);
    for (const auto& t : recording.submit()) {
      device_ms += t.ms;
      per_kernel[t.kernel] += t.ms;
    }
    benchmark::DoNotOptimize(model.finish().foreground.data);
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["device_ms"] = device_ms / n;
  for (const auto& [kernel, ms] : per_kernel) state.counters[kernel + "_ms"] = ms / n;
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kW * kH);
}

void BM_OpenCvMog2(benchmark::State& state, bool clean) {
  const Sequence& s = sequence();
  {
    // A peer must find the people, checked on a subtractor of its own: MOG2 learns the moving
    // boxes into its background within a few frames, and after one learned view calls them
    // shadows, so it is checked as it works best, 20 views learned, on the first frame.
    auto fresh = cv::createBackgroundSubtractorMOG2(500, 16, true);
    cv::Mat first;
    for (int i = 0; i < 20; ++i) fresh->apply(s.background, first);
    fresh->apply(s.frames[0], first);
    if (const std::string wrong = check_mask(first == 255, 0, 0.75, 0.01); !wrong.empty())
      return fail(state, "MOG2: " + wrong);
  }
  auto mog = cv::createBackgroundSubtractorMOG2(500, 16, true);
  cv::Mat mask;
  mog->apply(s.background, mask);
  const cv::Mat close = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  size_t k = 0;
  for (auto _ : state) {
    mog->apply(s.frames[k++ % kFrames], mask);
    if (clean) {
      cv::threshold(mask, mask, 200, 255, cv::THRESH_BINARY);  // drop MOG2's shadow value 127
      cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, close);
    }
    benchmark::DoNotOptimize(mask.data);
  }
  state.counters["threads"] = cv::getNumThreads();
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kW * kH);
}

const bool registered = [] {
  const Timing timing{5, 0.1};
  for (const char* label : {"cpu", "vulkan"})
    add_benchmark("Background/" + std::string(label) + "/640x480",
                  [=](benchmark::State& st) { BM_Background(st, label); }, timing);
  add_benchmark("Background/opencv_mog2/640x480", [](benchmark::State& st) { BM_OpenCvMog2(st, false); }, timing);
  add_benchmark("Background/opencv_mog2_close/640x480", [](benchmark::State& st) { BM_OpenCvMog2(st, true); }, timing);
  return true;
}();

}  // namespace
}  // namespace vkp::bench
