// Seed 003's depth-slice detector per frame on each backend, with the shipped model
// (models/slices.json), on five_people.pcd (640x480 Kinect, PCL's floor given, as the RDSF
// benchmark's frame): frames per second, regions and people per frame. The conversion, the
// histogram and the slice masks are the device work; the flood fills, the distance transforms and
// the RPROP fits run on the host. Peers in the same run: RdsfDetect/*, PlanViewDetect/* and
// OpenCV's HOG people detector (bench/rdsf_detector_bench.cpp); run with
// --benchmark_filter='SlicesDetect|PlanViewDetect|RdsfDetect'.
#include <chrono>
#include <filesystem>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "engine/slices/slices_detector.h"
#include "host/model_paths.h"
#include <vkpeople/io.hpp>

namespace vkp::bench {
namespace {

// The result against the CPU backend's (the same codes and masks, so the same regions and
// detections); empty when it passes.
std::string check(const slices::FrameResult& r, const slices::FrameResult& cpu) {
  if (cv::norm(r.images.codes, cpu.images.codes, cv::NORM_INF) != 0) return "the depth codes differ from the CPU backend's";
  if (cv::countNonZero(r.images.masks != cpu.images.masks) != 0) return "the slice masks differ from the CPU backend's";
  if (r.detections.size() != cpu.detections.size()) return "other detections than the CPU backend's";
  if (r.detections.size() < 4) return std::to_string(r.detections.size()) + " people found, at least 4 expected";
  return "";
}

void BM_SlicesDetect(benchmark::State& state, const std::string& label) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  const std::string model_path = default_model_path("slices.json");
  if (!std::filesystem::exists(model_path)) return fail(state, "models/slices.json not found");
  const std::filesystem::path pcd = std::filesystem::path(VKP_SOURCE_DIR) / "../shared/data/five_people/five_people.pcd";
  if (!std::filesystem::exists(pcd)) return skip(state, "../shared/data/five_people absent");
  const DepthFrame frame = load_depth_frame(pcd.string(), std::nullopt);
  const FloorPlane ground{{0.0103586, -0.997011, -0.0765573, 1.26614}};  // PCL's plane, DESIGN.md's sign
  const slices::Model model = slices::read_model(model_path);
  slices::Detector det(*b->backend, model);
  slices::FrameResult r = det.detect(frame, ground);  // warm-up
  slices::Detector reference(*find_backend("cpu")->backend, model);
  if (const std::string wrong = check(r, reference.detect(frame, ground)); !wrong.empty()) return fail(state, wrong);
  double regions = 0, people = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    r = det.detect(frame, ground);
    regions += static_cast<double>(r.candidates.size());
    people += static_cast<double>(r.detections.size());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double frames = static_cast<double>(state.iterations());
  state.counters["fps"] = frames / seconds;
  state.counters["regions"] = regions / frames;
  state.counters["people"] = people / frames;
}

const bool registered = [] {
  for (const char* label : {"cpu_1_thread", "cpu_2_threads", "vulkan"})
    add_benchmark("SlicesDetect/" + std::string(label) + "/five_people",
                  [=](benchmark::State& st) { BM_SlicesDetect(st, label); });
  return true;
}();

}  // namespace
}  // namespace vkp::bench
