#include "engine/floor/floor_plane_estimator.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "engine/core/error.h"

namespace vkp {

namespace {

using Vec3 = Eigen::Vector3d;
using Plane = Eigen::Vector4d;  // unit normal (a, b, c), d

// Planes closer than this are one surface: a floor and a table top (0.7 m apart) or a step
// (15 cm) stay apart, two fits of the same floor (a few degrees and centimetres) do not.
constexpr double kSameSurfaceDeg = 10;
constexpr double kSameSurfaceM = 0.10;
// "Below" means 90% of a plane's supporters at least 5 cm under the other plane: beyond the band
// of either, so noise cannot make a floor look below itself.
constexpr double kBelowMarginM = 0.05;
constexpr double kBelowFraction = 0.9;

// splitmix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators", OOPSLA
// 2014): tiny, and the same sequence on every platform, unlike std::uniform_int_distribution.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(((next() >> 32) * n) >> 32); }

 private:
  uint64_t state_;
};

struct Candidate {
  Plane plane;
  std::size_t support = 0;  // what ranks candidates (PlaneBand::support)
  std::size_t inliers = 0;
  double rms_m = 0;
};

Vec3 point(const DepthSamples& s, std::size_t i) { return {s.x[i], s.y[i], s.z[i]}; }

// Samples whose own normal lies in the floor cone: where RANSAC draws its triples, since walls,
// people's fronts and the like can only give planes the cone rejects.
std::vector<uint8_t> seed_mask(const DepthSamples& s, double cos_max_angle) {
  std::vector<uint8_t> seed(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) seed[i] = -s.ny[i] >= cos_max_angle;  // NaN: false
  return seed;
}

// A seed sample in a random cell within `radius` cells of sample i's, or -1 after a few misses.
// Nearby points mostly lie on one surface, so triples of them hit small surfaces far more often
// than triples drawn from the whole image.
int nearby_seed(const DepthSamples& s, const std::vector<uint8_t>& seed, std::size_t i, int radius, Rng& rng) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int x = s.cell_x(i) + static_cast<int>(rng.below(2 * radius + 1)) - radius;
    const int y = s.cell_y(i) + static_cast<int>(rng.below(2 * radius + 1)) - radius;
    if (x < 0 || y < 0 || x >= s.grid_width || y >= s.grid_height) continue;
    const int j = s.cell_sample[static_cast<std::size_t>(y) * s.grid_width + x];
    if (j >= 0 && static_cast<std::size_t>(j) != i && seed[j]) return j;
  }
  return -1;
}

// The plane through a, b, c with its normal on the image's up side (-y); nullopt when the
// triangle is so thin (angle at a under 6 deg) that its normal would be mostly noise.
std::optional<Plane> plane_through(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a, n = u.cross(v);
  if (n.squaredNorm() <= 0.01 * u.squaredNorm() * v.squaredNorm()) return std::nullopt;
  Vec3 unit = n.normalized();
  if (unit.y() > 0) unit = -unit;
  Plane p;
  p << unit, -unit.dot(a);
  return p;
}

// Below the camera (d > 0 with the normal up) and near the image's up direction.
bool floor_like(const Plane& p, double cos_max_angle) { return p[3] > 0 && -p[1] >= cos_max_angle; }

bool same_surface(const Plane& a, const Plane& b) {
  return a.head<3>().dot(b.head<3>()) > std::cos(kSameSurfaceDeg * M_PI / 180) && std::abs(a[3] - b[3]) < kSameSurfaceM;
}

std::vector<Candidate> ransac(const DepthSamples& s, const PlaneBand& band, const FloorPlaneOptions& o) {
  const double cos_max = std::cos(o.max_angle_from_up_deg * M_PI / 180);
  const std::vector<uint8_t> seed = seed_mask(s, cos_max);
  std::vector<uint32_t> seeds;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (seed[i]) seeds.push_back(static_cast<uint32_t>(i));
  std::vector<Candidate> out;
  if (seeds.size() < 3) return out;
  const int radius = std::max(2, s.grid_width / 4);
  Rng rng(o.seed);
  for (int h = 0; h < o.hypotheses; ++h) {
    const std::size_t i = seeds[rng.below(static_cast<uint32_t>(seeds.size()))];
    const int j = nearby_seed(s, seed, i, radius, rng), k = nearby_seed(s, seed, i, radius, rng);
    if (j < 0 || k < 0 || j == k) continue;
    const auto p = plane_through(point(s, i), point(s, j), point(s, k));
    if (p && floor_like(*p, cos_max)) out.push_back({*p, band.support(*p)});
  }
  return out;
}

// The best-supported planes that are not the same surface as a better one, best first.
std::vector<Candidate> distinct(std::vector<Candidate> all, int max_count) {
  std::stable_sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) { return a.support > b.support; });
  std::vector<Candidate> kept;
  for (const Candidate& c : all) {
    if (static_cast<int>(kept.size()) == max_count) break;
    if (std::none_of(kept.begin(), kept.end(), [&](const Candidate& k) { return same_surface(k.plane, c.plane); }))
      kept.push_back(c);
  }
  return kept;
}

// Each candidate refined on its inliers; those that stop looking like a floor or lose their
// support (min_support of the samples) drop out, and two that converge on one surface become one.
std::vector<Candidate> refine(const std::vector<Candidate>& raw, const PlaneBand& band, const FloorPlaneOptions& o) {
  const double cos_max = std::cos(o.max_angle_from_up_deg * M_PI / 180);
  const double min_support = std::max(3.0, o.min_support * band.size());
  std::vector<Candidate> out;
  for (const Candidate& c : raw) {
    const auto fit = band.refine(c.plane);
    if (!fit || fit->support < min_support || !floor_like(fit->plane, cos_max)) continue;
    out.push_back({fit->plane, fit->support, fit->inliers, fit->rms_m});
  }
  return distinct(out, static_cast<int>(out.size()));
}

// Plane `lower` lies below plane `upper` when nearly all of its supporters are clearly under
// `upper`: true of the floor under a table top, false of a plane tilted through the floor and
// the things on it, which shares floor points with it and has others above it.
bool lies_below(const Candidate& lower, const Candidate& upper, const DepthSamples& s, const PlaneBand& band) {
  const std::vector<uint32_t> on = band.supporters(lower.plane);
  std::size_t under = 0;
  for (uint32_t i : on) under += upper.plane.head<3>().dot(point(s, i)) + upper.plane[3] < -kBelowMarginM;
  return !on.empty() && under >= kBelowFraction * on.size();
}

// From the best-supported plane, step down to the best-supported plane with at least
// rival_support of its support that lies below it, until none does: a table top or box top is
// parallel to the floor but above it, and walls were excluded by the cone already.
const Candidate* lowest_supported(const std::vector<Candidate>& c, const DepthSamples& s, const PlaneBand& band,
                                  double rival_support) {
  if (c.empty()) return nullptr;
  const double needed = rival_support * c.front().support;  // c is sorted, best first
  const Candidate* floor = &c.front();
  // At most one step per candidate: crossing planes could otherwise each lie "below" the next.
  bool stepped = true;
  for (std::size_t steps = 0; stepped && steps < c.size(); ++steps) {
    stepped = false;
    for (const Candidate& x : c)
      if (&x != floor && x.support >= needed && lies_below(x, *floor, s, band)) {
        floor = &x;
        stepped = true;
        break;
      }
  }
  return floor;
}

}  // namespace

PinholeCamera frame_camera(const DepthFrame& frame) {
  require(frame.camera.has_value(), frame.source + ": no camera intrinsics for the floor plane (DepthFrame::camera)");
  return PinholeCamera(*frame.camera);
}

std::optional<FloorPlaneEstimate> estimate_floor_plane(const DepthSamples& samples, const FloorPlaneOptions& o) {
  if (samples.size() < 3) return std::nullopt;
  const PlaneBand band(samples, o.band);
  const std::vector<Candidate> floors = refine(distinct(ransac(samples, band, o), o.candidates), band, o);
  const Candidate* floor = lowest_supported(floors, samples, band, o.rival_support);
  if (floor == nullptr) return std::nullopt;
  FloorPlaneEstimate e;
  e.plane.coeffs = floor->plane;
  e.inliers = floor->inliers;
  e.support = floor->support;
  e.samples = samples.size();
  e.grid_step = samples.step;
  e.rms_m = floor->rms_m;
  return e;
}

std::optional<FloorPlaneEstimate> estimate_floor_plane(const DepthFrame& frame, const FloorPlaneOptions& o) {
  const int step = grid_step_for(frame.width, frame.height, o.target_samples);
  return estimate_floor_plane(sample_depth_grid(frame, frame_camera(frame), step), o);
}

std::optional<FloorPlane> floor_in_disparity(const DisparityMap& d, const StereoRig& rig, const std::string& source) {
  DepthFrame depth;
  depth.width = d.shape.width;
  depth.height = d.shape.height;
  depth.depth_m.resize(d.values.size());
  for (size_t i = 0; i < d.values.size(); ++i)
    depth.depth_m[i] = static_cast<float>(rig.depth_from_disparity(static_cast<double>(d.values[i]) / kDisparityScale));
  depth.camera = rig.left.intrinsics();
  depth.source = source;
  const std::optional<FloorPlaneEstimate> e = estimate_floor_plane(depth);
  return e ? std::optional<FloorPlane>(e->plane) : std::nullopt;
}

}  // namespace vkp
