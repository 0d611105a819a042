// Seed 000's template + asc detector per frame on each backend, with the shipped model
// (models/template.json), on a simulated overhead frame (640x480 stereo 5.5 m up, 45 degrees
// down; seed 954's first frame, a reported seed): subtraction stereo, the adaptive windows, the
// kernels and the cascade, clustering and 3D. The peer in the same run is OpenCV's HOG people
// detector on the left view (default SVM, detectMultiScale defaults): seed 000's reference.
// Run with --benchmark_filter='TemplateDetect|HogPeople'.
#include <chrono>
#include <filesystem>

#include <benchmark/benchmark.h>

#include <vkpeople/detector.hpp>
#include <vkpeople/io.hpp>

#include "bench/hog_people_peer.h"
#include "bench_support.h"
#include "engine/core/error.h"
#include "host/model_paths.h"
#include "sim/dataset_writer.h"

namespace vkp::bench {
namespace {

// The frame, simulated once into a scratch folder.
const SimDataset& overhead_dataset() {
  static const SimDataset d = [] {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vkpeople-bench-overhead-954";
    if (!std::filesystem::exists(dir / "scenario.json"))
      sim::write_dataset(sim::make_scenario("overhead", 954, 1), dir.string(), {});
    return open_dataset(dir.string());
  }();
  return d;
}

SensorFrame first_frame(const SimDataset& d) { return read_dataset_stereo_frame(d, 0); }

// What a detector of this backend finds against the CPU backend's: the same people.
std::string check(const Detections& r, const Detections& cpu) {
  if (r.people.size() != cpu.people.size()) return "other detections than the CPU backend's";
  if (r.people.empty()) return "no person found in the overhead frame";
  return "";
}

std::unique_ptr<PeopleDetector> make_detector(std::shared_ptr<Backend> backend, const SimDataset& d) {
  DetectorParams p;
  p.backend = std::move(backend);
  p.model_path = default_model_path("template.json");
  p.template_asc.background = read_background_views(d);
  return PeopleDetector::create("template", p);
}

// A backend the detector can share: the benchmark's own, not owned.
std::shared_ptr<Backend> borrowed(Backend& b) { return std::shared_ptr<Backend>(&b, [](Backend*) {}); }

void BM_TemplateDetect(benchmark::State& state, const std::string& label) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  if (!std::filesystem::exists(default_model_path("template.json"))) return fail(state, "models/template.json not found");
  const SimDataset& d = overhead_dataset();
  const SensorFrame frame = first_frame(d);
  auto det = make_detector(borrowed(*b->backend), d);
  Detections r = det->detect(frame);  // warm-up
  auto reference = make_detector(borrowed(*find_backend("cpu")->backend), d);
  if (const std::string wrong = check(r, reference->detect(frame)); !wrong.empty()) return fail(state, wrong);
  double windows = 0, people = 0;
  for (auto _ : state) {
    r = det->detect(frame);
    windows += static_cast<double>(r.windows_scanned);
    people += static_cast<double>(r.people.size());
  }
  const double frames = static_cast<double>(state.iterations());
  state.counters["windows"] = windows / frames;
  state.counters["people"] = people / frames;
}

void BM_HogPeople(benchmark::State& state) {
  const SimDataset& d = overhead_dataset();
  const SensorFrame frame = first_frame(d);
  HogPeoplePeer hog;
  const FloorPlane floor = floor_from_camera_to_world(*d.camera.camera_to_world);
  double people = 0;
  for (auto _ : state) people += static_cast<double>(hog.detect(frame.stereo->left, d.camera.stereo->left, floor).size());
  state.counters["people"] = people / static_cast<double>(state.iterations());
}

const bool registered = [] {
  for (const char* label : {"cpu_1_thread", "cpu_2_threads", "vulkan"})
    add_benchmark("TemplateDetect/" + std::string(label) + "/overhead_954",
                  [=](benchmark::State& st) { BM_TemplateDetect(st, label); });
  add_benchmark("HogPeople/opencv/overhead_954", BM_HogPeople);
  return true;
}();

}  // namespace
}  // namespace vkp::bench
