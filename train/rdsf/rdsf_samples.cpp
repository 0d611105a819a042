#include "train/rdsf/rdsf_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/geometry/projection.h"

namespace vkp::rdsf {

const char* kind_name(SampleKind k) {
  switch (k) {
    case SampleKind::kPositive: return "positive";
    case SampleKind::kScan: return "scan";
    case SampleKind::kNearMiss: return "near_miss";
    case SampleKind::kObject: return "object";
    case SampleKind::kMined: return "mined";
  }
  return "";
}

std::vector<TruthOnFloor> truth_on_floor(const FrameDetections& truth, const FloorPlane& ground,
                                         const SampleOptions& o) {
  std::vector<TruthOnFloor> out;
  for (const Detection& d : truth.detections) {
    const bool visible = d.visible.value_or(1.0) >= o.min_visible;
    out.push_back({ground.project(d.center), visible && d.pose != "sitting"});
  }
  return out;
}

double floor_distance_to_people(const Eigen::Vector3d& p, const std::vector<TruthOnFloor>& people) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : people) best = std::min(best, (t.floor_point - p).norm());
  return best;
}

std::mt19937_64 frame_rng(uint64_t seed, int dataset, int frame) {
  // splitmix64 of the three numbers, so neighbouring frames get unrelated streams.
  uint64_t x = seed ^ (static_cast<uint64_t>(dataset) << 40) ^ (static_cast<uint64_t>(frame) << 8);
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return std::mt19937_64(x ^ (x >> 31));
}

double valid_fraction(const DepthFrame& f, const Window& w, const Model& m, bool binned_only) {
  const std::vector<float> edges = m.binning.edges();
  const ImageBox& b = w.box;
  const int x0 = std::clamp(static_cast<int>(std::round(b.u)), 0, f.width);
  const int y0 = std::clamp(static_cast<int>(std::round(b.v)), 0, f.height);
  const int x1 = std::clamp(static_cast<int>(std::round(b.u + b.w)), x0, f.width);
  const int y1 = std::clamp(static_cast<int>(std::round(b.v + b.h * m.window_top_fraction)), y0, f.height);
  const double area = static_cast<double>(x1 - x0) * (y1 - y0);
  if (area <= 0) return 0;
  size_t valid = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const float z = f.at(x, y);
      valid += z > 0 && std::isfinite(z) && (!binned_only || (z >= edges.front() && z < edges.back()));
    }
  return valid / area;
}

namespace {

struct Context {
  const Detector& det;
  const DepthFrame& frame;
  const PinholeCamera& camera;
  const FloorPlane& ground;
  const std::vector<TruthOnFloor>& people;
  const SampleOptions& o;
  std::mt19937_64& rng;
  std::vector<Sample>& out;

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

  // The window at p if it passes the scan's tests.
  // Positives must also have that share of pixels inside the histograms' depth range: a person
  // beyond it (7.5 m for 25 x 0.3 m bins; most of the overhead camera's view) has empty
  // histograms, nothing to learn from. Negatives keep the scan's own test, so that such empty
  // windows are learnt as what they are at detection time.
  bool add(const Eigen::Vector3d& p, int8_t label, SampleKind kind) {
    auto w = det.window_at(frame, camera, ground, p);
    if (!w || valid_fraction(frame, *w, det.model(), label > 0) < det.options().min_valid ||
        !det.has_depth_support(frame, ground, *w))
      return false;
    out.push_back({std::move(*w), label, kind});
    return true;
  }
};

void add_positives(Context& c) {
  const Pose to_camera = floor_to_camera(c.ground);
  const Eigen::Vector3d ax = to_camera.rotation.col(0), ay = to_camera.rotation.col(1);
  for (const auto& t : c.people) {
    if (!t.positive) continue;
    for (int k = 0; k < c.o.positive_variants; ++k) {
      const double dx = c.uniform(-c.o.jitter_m, c.o.jitter_m), dy = c.uniform(-c.o.jitter_m, c.o.jitter_m);
      c.add(t.floor_point + dx * ax + dy * ay, 1, SampleKind::kPositive);
    }
  }
}

void add_near_misses(Context& c) {
  const Pose to_camera = floor_to_camera(c.ground);
  const Eigen::Vector3d ax = to_camera.rotation.col(0), ay = to_camera.rotation.col(1);
  for (const auto& t : c.people) {
    if (!t.positive) continue;
    for (int k = 0, tries = 0; k < c.o.near_misses && tries < 8 * c.o.near_misses; ++tries) {
      const double angle = c.uniform(0, 2 * M_PI), r = c.uniform(c.o.near_min_m, c.o.near_max_m);
      const Eigen::Vector3d p = t.floor_point + r * (std::cos(angle) * ax + std::sin(angle) * ay);
      if (floor_distance_to_people(p, c.people) >= c.o.near_min_m && c.add(p, -1, SampleKind::kNearMiss)) ++k;
    }
  }
}

void add_scan_negatives(Context& c) {
  std::vector<Window> scan = c.det.scan(c.frame, c.camera, c.ground);
  std::erase_if(scan, [&](const Window& w) { return floor_distance_to_people(w.floor_point, c.people) < c.o.clearance_m; });
  std::shuffle(scan.begin(), scan.end(), c.rng);
  for (int k = 0; k < c.o.scan_negatives && k < static_cast<int>(scan.size()); ++k)
    c.out.push_back({std::move(scan[k]), -1, SampleKind::kScan});
}

void add_object_negatives(Context& c) {
  std::uniform_int_distribution<int> px(0, c.frame.width - 1), py(0, c.frame.height - 1);
  for (int k = 0, tries = 0; k < c.o.object_negatives && tries < 50 * c.o.object_negatives; ++tries) {
    const int x = px(c.rng), y = py(c.rng);
    const float z = c.frame.at(x, y);
    if (!(z > 0) || !std::isfinite(z)) continue;
    const Eigen::Vector3d p = c.camera.back_project(x, y, z);
    const double h = c.ground.height_of(p);
    if (h < 0.3 || h > 2.0) continue;
    const Eigen::Vector3d foot = c.ground.project(p);
    if (floor_distance_to_people(foot, c.people) < c.o.clearance_m) continue;
    if (c.add(foot, -1, SampleKind::kObject)) ++k;
  }
}

}  // namespace

std::vector<Sample> frame_samples(const Detector& det, const DepthFrame& frame, const PinholeCamera& camera,
                                  const FloorPlane& ground, const std::vector<TruthOnFloor>& people,
                                  const SampleOptions& o, std::mt19937_64& rng) {
  std::vector<Sample> out;
  Context c{det, frame, camera, ground, people, o, rng, out};
  add_positives(c);
  add_near_misses(c);
  add_scan_negatives(c);
  add_object_negatives(c);
  return out;
}

}  // namespace vkp::rdsf
