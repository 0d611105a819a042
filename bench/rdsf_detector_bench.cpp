// The RDSF detector per frame on each backend, with the shipped model (models/rdsf.json):
// frames and windows per second, windows per frame and the mean number of weak classifiers the
// soft cascade lets each window evaluate. Frames: five_people.pcd (640x480 Kinect, PCL's floor
// given, as PCL's own benchmark figure is measured) and a simulated corridor ToF frame (176x144, two people in reach).
// Peer: what a pile of OpenCV calls does for people, OpenCV's HOG people detector (Dalal-Triggs,
// cv::HOGDescriptor::getDefaultPeopleDetector, detectMultiScale with its defaults) on the same
// frame's colour image; PCL itself is not built here.
#include <chrono>
#include <filesystem>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "bench_support.h"
#include "engine/core/error.h"
#include <vkpeople/io.hpp>
#include "engine/rdsf/rdsf_detector.h"
#include "sim/dataset_writer.h"
#include "sim/simulator.h"
#include "host/model_paths.h"

namespace vkp::bench {
namespace {

struct BenchFrame {
  DepthFrame frame;
  FloorPlane ground;
};

std::optional<BenchFrame> five_people() {
  const std::filesystem::path p = std::filesystem::path(VKP_SOURCE_DIR) / "../shared/data/five_people/five_people.pcd";
  if (!std::filesystem::exists(p)) return std::nullopt;
  // PCL's plane for this frame (README of shared/data), in DESIGN.md's sign.
  return BenchFrame{load_depth_frame(p.string(), std::nullopt), FloorPlane{{0.0103586, -0.997011, -0.0765573, 1.26614}}};
}

BenchFrame corridor() {
  // Seed 952, frame 15 (scripts/evaluate_rdsf's corridor sequence): two people within the ToF's reach.
  const sim::Scenario s = sim::make_scenario("corridor", 952, 16);
  sim::RenderedFrame r = sim::render_frame(s, 15);
  r.depth.camera = s.setup.depth.intrinsics();
  return {r.depth, sim::ground_plane_of(s)};
}

void BM_RdsfDetect(benchmark::State& state, const std::string& label, const std::string& which) {
  BenchBackend* b = find_backend(label);
  const std::string model_path = default_model_path("rdsf.json");
  if (b == nullptr || !std::filesystem::exists(model_path)) {
    state.SkipWithError(b == nullptr ? "backend not available" : "models/rdsf.json not found");
    return;
  }
  std::optional<BenchFrame> f = which == "five_people" ? five_people() : std::optional<BenchFrame>(corridor());
  if (!f) {
    state.SkipWithError("../shared/data/five_people absent");
    return;
  }
  rdsf::Detector det(*b->backend, rdsf::read_model(model_path));
  const PinholeCamera camera(*f->frame.camera);
  rdsf::FrameResult r = det.detect(f->frame, camera, f->ground);  // warm-up
  double windows = 0, evaluated = 0, people = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    r = det.detect(f->frame, camera, f->ground);
    windows += static_cast<double>(r.windows.size());
    for (const auto& s : r.scores) evaluated += s.evaluated;
    people += static_cast<double>(r.detections.size());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double frames = static_cast<double>(state.iterations());
  state.counters["fps"] = frames / seconds;
  state.counters["windows"] = windows / frames;
  state.counters["windows_per_s"] = windows / seconds;
  state.counters["weak_per_window"] = windows > 0 ? evaluated / windows : 0;
  state.counters["people"] = people / frames;
}

void BM_OpenCvHogPeople(benchmark::State& state) {
  std::optional<BenchFrame> f = five_people();
  if (!f || !f->frame.has_rgb()) {
    state.SkipWithError("../shared/data/five_people absent");
    return;
  }
  const cv::Mat rgb(f->frame.height, f->frame.width, CV_8UC3, f->frame.rgb.data());
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::HOGDescriptor hog;
  hog.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
  std::vector<cv::Rect> found;
  for (auto _ : state) {
    hog.detectMultiScale(bgr, found);
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["people"] = static_cast<double>(found.size());
}
BENCHMARK(BM_OpenCvHogPeople)->Name("RdsfDetect/opencv_hog_peer/five_people_colour")->Unit(benchmark::kMillisecond)
    ->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.05)->UseRealTime();

const bool registered = [] {
  for (const char* label : {"cpu", "vulkan"})
    for (const char* which : {"five_people", "corridor"})
      benchmark::RegisterBenchmark(("RdsfDetect/" + std::string(label) + "/" + which).c_str(), BM_RdsfDetect,
                                   std::string(label), std::string(which))
          ->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->MinTime(0.05)->UseRealTime();
  return true;
}();

}  // namespace
}  // namespace vkp::bench
