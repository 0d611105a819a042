// Inputs shared by the Y-D plane suites: random disparity maps with the awkward values, a rig for
// any image size, a real Middlebury truth map, and a small simulated robot-thermal dataset
// (written once per test process).
#pragma once
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include <vkpeople/io.hpp>
#include "sim/dataset_writer.h"
#include "sim/scenarios.h"
#include "eval/disparity_metric.h"
#include "engine/stereo/yd_params.h"
#include "test_support.h"

namespace vkp::test {

// Values round(16 d) for d in [0, max_disparity + 3] px with 25% holes (0), and the values that
// sit on bin edges or past the plane (1, 65535, multiples of 16 +- 1).
inline std::vector<uint16_t> random_disparity(const ImageShape& s, double max_disparity, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> value(1, static_cast<int>((max_disparity + 3) * 16));
  std::uniform_int_distribution<int> kind(0, 19);
  std::vector<uint16_t> d(s.pixels());
  for (auto& v : d) {
    const int k = kind(rng);
    if (k < 5) v = 0;
    else if (k == 5) v = 1;
    else if (k == 6) v = 65535;
    else if (k == 7) v = static_cast<uint16_t>(value(rng) / 16 * 16 + 1);
    else v = static_cast<uint16_t>(value(rng));
  }
  return d;
}

// A level rig 1.375 m up (seed 002's HR) whose focal length scales with the image width as the
// robot-thermal scenario's 531.4 px at 640 px, B = 0.12 m.
inline YdParams yd_test_params(const ImageShape& s) {
  StereoRig rig;
  const double f = 531.4 * s.width / 640.0;
  rig.left = PinholeCamera(Intrinsics{f, f, (s.width - 1) / 2.0, (s.height - 1) / 2.0, s.width, s.height});
  rig.baseline_m = 0.12;
  return yd_params_from_rig(rig, std::nullopt);
}

// Middlebury teddy's true left disparity as round(16 d), 0 = unknown; empty when the data is absent.
inline std::vector<uint16_t> teddy_disparity(ImageShape& shape) {
  const auto dir = shared_data_dir();
  if (dir.empty()) return {};
  const MiddleburyPair p = load_middlebury_pair(dir.string(), "teddy");
  shape = p.truth.shape;
  std::vector<uint16_t> out(p.truth.disparity.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = static_cast<uint16_t>(std::lround(16.0 * p.truth.disparity[i]));
  return out;
}

// Four frames of robot-thermal for a seed (7 unless given), written once per process into a
// temp folder and read back.
inline const SimDataset& robot_thermal_dataset(uint64_t seed = 7) {
  static std::map<uint64_t, SimDataset> written;
  if (auto it = written.find(seed); it != written.end()) return it->second;
  const auto dir = temp_dir("yd-robot-thermal-" + std::to_string(seed)) / "data";
  sim::WriteOptions o;
  o.threads = 2;
  sim::write_dataset(sim::make_scenario("robot-thermal", seed, 4), dir.string(), o);
  return written[seed] = open_dataset(dir.string());
}

// A frame's true disparity map (16-bit round(16 d)).
inline std::vector<uint16_t> read_disparity_png(const std::string& path, ImageShape& shape) {
  const cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  require(!m.empty() && m.type() == CV_16UC1, path + ": not a 16-bit disparity PNG");
  shape = {m.cols, m.rows};
  return std::vector<uint16_t>(m.begin<uint16_t>(), m.end<uint16_t>());
}

}  // namespace vkp::test
