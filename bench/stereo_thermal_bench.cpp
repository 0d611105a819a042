// Seed 002's detectors per frame on each backend: the whole stereo + thermal detector
// (--method stereo-thermal: block matching, the floor cut, the Y-D plane, segmentation, cut-out,
// verification, the filter bank and the fusion) on a simulated robot-thermal frame (seed 955's
// first frame, a reported seed), and the thermal-only detector on a real LLVIP infrared frame
// (1280x1024). Peers in the same run: OpenCV's StereoBM on the same stereo pair (the disparity
// every stereo detector starts from), and the filter bank written with OpenCV's array operations.
// Run with --benchmark_filter='StereoThermal|ThermalPeople|ThermalBank|StereoBMPeer'.
#include <filesystem>

#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <vkpeople/detector.hpp>
#include <vkpeople/io.hpp>
#include <vkpeople/thermal.hpp>

#include "bench_support.h"
#include "engine/thermal/thermal_model.h"
#include "host/model_paths.h"
#include "sim/dataset_writer.h"

namespace vkp::bench {
namespace {

namespace fs = std::filesystem;

const SimDataset& robot_dataset() {
  static const SimDataset d = [] {
    const fs::path dir = fs::temp_directory_path() / "vkpeople-bench-robot-thermal-955";
    if (!fs::exists(dir / "scenario.json")) sim::write_dataset(sim::make_scenario("robot-thermal", 955, 1), dir.string(), {});
    return open_dataset(dir.string());
  }();
  return d;
}

SensorFrame robot_frame() { return read_dataset_stereo_frame(robot_dataset(), 0); }

std::shared_ptr<Backend> borrowed(Backend& b) { return std::shared_ptr<Backend>(&b, [](Backend*) {}); }

void BM_StereoThermal(benchmark::State& state, const std::string& label) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  if (!fs::exists(default_model_path("thermal.json"))) return fail(state, "models/thermal.json not found");
  const SensorFrame frame = robot_frame();
  DetectorParams p;
  p.backend = borrowed(*b->backend);
  p.model_path = default_model_path("thermal.json");
  auto det = PeopleDetector::create("stereo-thermal", p);
  Detections r = det->detect(frame);  // warm-up
  p.backend = borrowed(*find_backend("cpu")->backend);
  if (PeopleDetector::create("stereo-thermal", p)->detect(frame).people.size() != r.people.size())
    return fail(state, "other detections than the CPU backend's");
  double people = 0;
  for (auto _ : state) people += static_cast<double>(det->detect(frame).people.size());
  state.counters["people"] = people / static_cast<double>(state.iterations());
}

void BM_StereoBMPeer(benchmark::State& state) {
  const SensorFrame frame = robot_frame();
  const GrayImage& l = frame.stereo->left;
  const GrayImage& r = frame.stereo->right;
  const cv::Mat left(l.shape.height, l.shape.width, CV_8UC1, const_cast<uint8_t*>(l.pixels.data()));
  const cv::Mat right(r.shape.height, r.shape.width, CV_8UC1, const_cast<uint8_t*>(r.pixels.data()));
  cv::Ptr<cv::StereoBM> bm = cv::StereoBM::create(64, 11);
  cv::Mat d;
  for (auto _ : state) bm->compute(left, right, d);
}

const fs::path llvip_frame() { return fs::path(VKP_SOURCE_DIR) / ".." / "shared" / "data" / "llvip_dev" / "infrared" / "010004.jpg"; }

void BM_ThermalPeople(benchmark::State& state, const std::string& label) {
  BenchBackend* b = require_backend(state, label);
  if (b == nullptr) return;
  if (!fs::exists(llvip_frame())) return skip(state, "../shared/data/llvip_dev absent");
  const ThermalImage image = read_thermal_image(llvip_frame().string());
  ThermalDetectorParams p;
  p.backend = borrowed(*b->backend);
  p.model_path = default_model_path("thermal.json");
  auto det = ThermalPeopleDetector::create(p);
  det->detect(image);  // warm-up
  for (auto _ : state) benchmark::DoNotOptimize(det->detect(image).people.size());
}

// The same bank (the shipped intensity part) with OpenCV's array operations: per filter the
// Gaussian of the clipped difference, then the max.
void BM_ThermalBankOpenCv(benchmark::State& state) {
  if (!fs::exists(llvip_frame())) return skip(state, "../shared/data/llvip_dev absent");
  const ThermalImage image = read_thermal_image(llvip_frame().string());
  const thermal::Model m = thermal::read_model(default_model_path("thermal.json"));
  cv::Mat values(image.shape.height, image.shape.width, CV_16UC1, const_cast<uint16_t*>(image.values.data()));
  cv::Mat v;
  values.convertTo(v, CV_32F);
  cv::Mat out, d, g, inside;
  for (auto _ : state) {
    out = cv::Mat::zeros(v.size(), CV_32F);
    for (const ThermalFilter& f : m.intensity->bank) {
      cv::subtract(v, f.mean, d);
      cv::multiply(d, d, g, -1.0 / (f.spread * f.spread));
      cv::exp(g, g);
      g = g * (f.high - f.low) + f.low;
      inside = cv::abs(d) < f.spread;
      g.setTo(0, ~inside);
      cv::max(out, g, out);
    }
  }
}

const bool registered = [] {
  for (const char* label : {"cpu_1_thread", "cpu_2_threads", "vulkan"})
    add_benchmark("StereoThermal/" + std::string(label) + "/robot_thermal_955",
                  [=](benchmark::State& st) { BM_StereoThermal(st, label); });
  add_benchmark("StereoBMPeer/opencv/robot_thermal_955", BM_StereoBMPeer);
  for (const char* label : {"cpu_1_thread", "cpu_2_threads", "vulkan"})
    add_benchmark("ThermalPeople/" + std::string(label) + "/llvip_010004",
                  [=](benchmark::State& st) { BM_ThermalPeople(st, label); });
  add_benchmark("ThermalBank/opencv/llvip_010004", BM_ThermalBankOpenCv);
  return true;
}();

}  // namespace
}  // namespace vkp::bench
