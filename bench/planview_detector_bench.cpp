// Seed 004's plan-view detector per frame on each backend, with the shipped model
// (models/planview.json), on five_people.pcd (640x480 Kinect, PCL's floor given, as the RDSF
// benchmark's frame): frames per second, blobs and people per frame. The density kernel is the
// only device work; blobs, silhouettes and the SVM run on the host. Peers in the same run:
// RdsfDetect/* and OpenCV's HOG people detector (bench/rdsf_detector_bench.cpp); run with
// --benchmark_filter='PlanViewDetect|RdsfDetect'.
#include <chrono>
#include <filesystem>

#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "engine/planview/planview_detector.h"
#include "host/model_paths.h"
#include <vkpeople/io.hpp>

namespace vkp::bench {
namespace {

// The result against the CPU backend's (the same density, so the same blobs and detections) and
// the five people; empty when it passes.
std::string check(const planview::FrameResult& r, const planview::FrameResult& cpu) {
  if (cv::norm(r.density, cpu.density, cv::NORM_INF) != 0) return "the density image differs from the CPU backend's";
  if (r.detections.size() != cpu.detections.size()) return "other detections than the CPU backend's";
  if (r.detections.size() != 5) return std::to_string(r.detections.size()) + " people found, 5 expected";
  return "";
}

void BM_PlanViewDetect(benchmark::State& state, const std::string& label) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  const std::string model_path = default_model_path("planview.json");
  if (!std::filesystem::exists(model_path)) return fail(state, "models/planview.json not found");
  const std::filesystem::path pcd = std::filesystem::path(VKP_SOURCE_DIR) / "../shared/data/five_people/five_people.pcd";
  if (!std::filesystem::exists(pcd)) return skip(state, "../shared/data/five_people absent");
  const DepthFrame frame = load_depth_frame(pcd.string(), std::nullopt);
  const FloorPlane ground{{0.0103586, -0.997011, -0.0765573, 1.26614}};  // PCL's plane, DESIGN.md's sign
  const planview::Model model = planview::read_model(model_path);
  planview::Detector det(*b->backend, model);
  planview::FrameResult r = det.detect(frame, ground);  // warm-up
  planview::Detector reference(*find_backend("cpu")->backend, model);
  if (const std::string wrong = check(r, reference.detect(frame, ground)); !wrong.empty()) return fail(state, wrong);
  double blobs = 0, people = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    r = det.detect(frame, ground);
    blobs += static_cast<double>(r.candidates.size());
    people += static_cast<double>(r.detections.size());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double frames = static_cast<double>(state.iterations());
  state.counters["fps"] = frames / seconds;
  state.counters["blobs"] = blobs / frames;
  state.counters["people"] = people / frames;
}

const bool registered = [] {
  for (const char* label : {"cpu_1_thread", "cpu_2_threads", "vulkan"})
    add_benchmark("PlanViewDetect/" + std::string(label) + "/five_people",
                  [=](benchmark::State& st) { BM_PlanViewDetect(st, label); });
  return true;
}();

}  // namespace
}  // namespace vkp::bench
