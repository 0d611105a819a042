#include "eval/perturbed_truth.h"

#include <algorithm>
#include <random>

#include "engine/core/error.h"
#include "engine/geometry/projection.h"

namespace vkp {

namespace {

struct FloorArea {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(1e300), max = Eigen::Vector2d::Constant(-1e300);
  void add(const Eigen::Vector2d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return min.x() > max.x(); }
};

Detection detection_at(const Pose& floor_to_cam, const Eigen::Vector2d& p, double center_height, double height) {
  Detection d;
  d.center = floor_to_cam.apply(Eigen::Vector3d(p.x(), p.y(), center_height));
  d.height = height;
  d.score = 1;
  d.method = "perturbed";
  return d;
}

}  // namespace

DetectionsFile perturb_truth(const DetectionsFile& truth, const PerturbOptions& o, const std::string& name) {
  require(truth.ground_plane.has_value(), name + ": the truth has no ground_plane to perturb positions on");
  // Written so that NaN fails too; the bounds keep an absurd request from filling the memory.
  require(o.drop >= 0 && o.drop <= 1, "PerturbOptions::drop: must be a probability, in 0..1");
  require(o.false_per_frame >= 0 && o.false_per_frame <= 100, "PerturbOptions::false_per_frame: must be in 0..100");
  require(o.jitter_m >= 0 && o.jitter_m <= 10, "PerturbOptions::jitter_m: must be in 0..10 metres");
  const Pose to_cam = floor_to_camera(*truth.ground_plane);
  const Pose to_floor = to_cam.inverse();
  FloorArea area;
  for (const auto& f : truth.frames)
    for (const auto& d : f.detections) area.add(to_floor.apply(d.center).head<2>());
  std::mt19937_64 rng(o.seed);
  std::bernoulli_distribution dropped(o.drop);
  std::normal_distribution<double> jitter(0, o.jitter_m);
  std::poisson_distribution<int> false_count(o.false_per_frame);
  DetectionsFile out = truth;
  for (auto& f : out.frames) {
    std::vector<Detection> dets;
    for (const Detection& t : f.detections) {
      if (t.visible.value_or(1) <= 0 || dropped(rng)) continue;
      const Eigen::Vector3d p = to_floor.apply(t.center);
      const Eigen::Vector2d moved = p.head<2>() + Eigen::Vector2d(jitter(rng), jitter(rng));
      Detection d = detection_at(to_cam, moved, p.z(), t.height);
      d.box = t.box;
      dets.push_back(d);
    }
    const int n = area.empty() ? 0 : false_count(rng);
    for (int k = 0; k < n; ++k) {
      std::uniform_real_distribution<double> x(area.min.x(), area.max.x()), y(area.min.y(), area.max.y());
      const Eigen::Vector2d p(x(rng), y(rng));
      dets.push_back(detection_at(to_cam, p, 0.85, 1.7));
    }
    f.detections = std::move(dets);
  }
  return out;
}

}  // namespace vkp
