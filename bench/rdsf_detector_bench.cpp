// The RDSF detector per frame on each backend, with the shipped model (models/rdsf.json):
// frames and windows per second, windows per frame and the mean number of weak classifiers the
// soft cascade lets each window evaluate. Frames: five_people.pcd (640x480 Kinect, PCL's floor
// given, as PCL's own benchmark figure is measured) and a simulated corridor ToF frame (176x144, two people in reach).
// The CPU backend runs with 1 and 2 threads (cpu_1_thread, cpu_2_threads), the Vulkan one on
// whatever device there is. Peers: PCL's ground-based people detector on the same cloud and
// floor (when CMake found PCL: bench/pcl_people_peer.h; its classifier file named by
// VKPEOPLE_PCL_SVM), and what a pile of OpenCV calls does for people, OpenCV's HOG people
// detector (Dalal-Triggs, cv::HOGDescriptor::getDefaultPeopleDetector, detectMultiScale with its
// defaults) on the same frame's colour image.
#include <chrono>
#include <cmath>
#include <cstdlib>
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
#ifdef VKP_HAVE_PCL
#include "pcl_people_peer.h"
#endif

namespace vkp::bench {
namespace {

struct BenchFrame {
  DepthFrame frame;
  FloorPlane ground;
};

std::filesystem::path five_people_path() {
  return std::filesystem::path(VKP_SOURCE_DIR) / "../shared/data/five_people/five_people.pcd";
}

std::optional<BenchFrame> five_people() {
  const std::filesystem::path p = five_people_path();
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

// What the shipped model finds in each frame (tests/detect_cli_test.cpp asserts the five): on the
// corridor frame its two people and a weak false detection 6.2 m away (score 0.18 against a
// detection threshold of 0.16).
size_t expected_people(const std::string& which) { return which == "five_people" ? 5 : 3; }

// The result against the CPU backend's (the same windows, scores within 1e-4, the same
// detections) and the people the frame holds; empty when it passes.
std::string check_detections(const rdsf::FrameResult& r, const rdsf::FrameResult& cpu, const std::string& which) {
  if (r.windows.empty() || r.scores.size() != r.windows.size()) return "no windows scored";
  if (r.windows.size() != cpu.windows.size()) return "other windows than the CPU backend's";
  for (size_t i = 0; i < r.scores.size(); ++i)
    if (std::abs(r.scores[i].score - cpu.scores[i].score) > 1e-4f || r.scores[i].evaluated != cpu.scores[i].evaluated)
      return "window " + std::to_string(i) + " scores differently from the CPU backend";
  if (r.detections.size() != cpu.detections.size()) return "other detections than the CPU backend's";
  for (size_t i = 0; i < r.detections.size(); ++i)
    if ((r.detections[i].center - cpu.detections[i].center).norm() > 1e-3)
      return "detection " + std::to_string(i) + " is elsewhere than the CPU backend's";
  if (r.detections.size() != expected_people(which)) {
    std::string found;
    for (const auto& d : r.detections)
      found += " (" + std::to_string(d.center.x()) + ", " + std::to_string(d.center.z()) + "; " + std::to_string(d.score) + ")";
    return std::to_string(r.detections.size()) + " people found, " + std::to_string(expected_people(which)) +
           " expected: (x, z; score)" + found;
  }
  return "";
}

void BM_RdsfDetect(benchmark::State& state, const std::string& label, const std::string& which) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  const std::string model_path = default_model_path("rdsf.json");
  if (!std::filesystem::exists(model_path)) return fail(state, "models/rdsf.json not found");
  std::optional<BenchFrame> f = which == "five_people" ? five_people() : std::optional<BenchFrame>(corridor());
  if (!f) return skip(state, "../shared/data/five_people absent");
  const rdsf::Model model = rdsf::read_model(model_path);
  rdsf::Detector det(*b->backend, model);
  const PinholeCamera camera(*f->frame.camera);
  rdsf::FrameResult r = det.detect(f->frame, camera, f->ground);  // warm-up
  rdsf::Detector reference(*find_backend("cpu")->backend, model);
  if (const std::string wrong = check_detections(r, reference.detect(f->frame, camera, f->ground), which); !wrong.empty())
    return fail(state, wrong);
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
  if (!f || !f->frame.has_rgb()) return skip(state, "../shared/data/five_people absent");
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
  // Checked after timing (the loop leaves the last result): a peer that finds nobody is no peer.
  if (found.empty()) fail(state, "OpenCV's HOG found nobody in five_people");
}

// PCL's detector as PCL's test runs it on this frame: the floor given (PCL's sign), the HOG
// confirmation on; the time is compute() alone, as ours is detect() alone on a loaded frame.
void BM_PclPeople(benchmark::State& state) {
#ifdef VKP_HAVE_PCL
  if (!std::filesystem::exists(five_people_path())) return skip(state, "../shared/data/five_people absent");
  const char* svm = std::getenv("VKPEOPLE_PCL_SVM");
  if (svm == nullptr || !std::filesystem::exists(svm))
    return skip(state,
                "set VKPEOPLE_PCL_SVM to PCL's trainedLinearSVMForPeopleDetectionWithHOG.yaml (people/data/ of "
                "PCL's sources; Debian's libpcl-dev does not ship it)");
  const float ground[4] = {-0.0103586f, 0.997011f, 0.0765573f, -1.26614f};
  PclPeopleDetector pcl(five_people_path().string(), svm, ground);
  int people = pcl.detect();  // warm-up, and the check: PCL's test expects 5
  if (people != 5) return fail(state, "PCL's detector found " + std::to_string(people) + " people, its test expects 5");
  for (auto _ : state) people = pcl.detect();
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["people"] = people;
#else
  skip(state, "built without PCL: install PCL's people module (Debian: libpcl-dev) and configure again");
#endif
}

const bool registered = [] {
  for (const char* label : {"cpu_1_thread", "cpu_2_threads", "vulkan"})
    for (const char* which : {"corridor", "five_people"})  // the smaller frame first: the smoke run's
      add_benchmark("RdsfDetect/" + std::string(label) + "/" + which,
                    [=](benchmark::State& st) { BM_RdsfDetect(st, label, which); });
  add_benchmark("RdsfDetect/pcl_people_peer/five_people", BM_PclPeople);
  add_benchmark("RdsfDetect/opencv_hog_peer/five_people_colour", BM_OpenCvHogPeople);
  return true;
}();

}  // namespace
}  // namespace vkp::bench
