#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "engine/rdsf/rdsf_detector.h"

namespace vkp::rdsf {

namespace {

// Epanechnikov kernel of radius h (Comaniciu & Meer, seed 001's ref. 11): its mean-shift step
// is the weighted mean of the points within h. Points are bucketed in cubes of side h, so an
// ascent visits only the 27 cubes around it.
struct Grid {
  double cell;
  std::unordered_map<int64_t, std::vector<int>> cells;

  // 21 bits per axis (±2^20 cells of 0.3 m: ±300 km), packed, so no two neighbours share a key.
  static int64_t key(int64_t x, int64_t y, int64_t z) {
    return ((x & 0x1FFFFF) << 42) | ((y & 0x1FFFFF) << 21) | (z & 0x1FFFFF);
  }
  Eigen::Array3i coords(const Eigen::Vector3d& p) const { return (p.array() / cell).floor().cast<int>(); }

  Grid(const std::vector<Eigen::Vector3d>& pts, double c) : cell(c) {
    for (size_t i = 0; i < pts.size(); ++i) {
      const auto k = coords(pts[i]);
      cells[key(k.x(), k.y(), k.z())].push_back(static_cast<int>(i));
    }
  }
  template <class F>
  void around(const Eigen::Vector3d& p, F&& visit) const {
    const auto k = coords(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(key(k.x() + dx, k.y() + dy, k.z() + dz));
          if (it == cells.end()) continue;
          for (int i : it->second) visit(i);
        }
  }
};

// One mean-shift ascent from `start`: x <- Σ w_i g(|x - x_i|²/h²) x_i / Σ w_i g(...) (seed 001
// eq. 12), g = 1 inside the radius and 0 outside (the Epanechnikov kernel's profile derivative).
// A Gaussian of σ = h cannot be used here: a mixture of two equal Gaussians is unimodal unless
// they are more than 2σ apart, and people shoulder to shoulder stand 0.35-0.5 m apart.
Eigen::Vector3d ascend(Eigen::Vector3d x, const std::vector<Eigen::Vector3d>& pts, const std::vector<double>& w,
                       const Grid& grid, double h) {
  const double h2 = h * h;
  for (int iter = 0; iter < 100; ++iter) {
    Eigen::Vector3d num = Eigen::Vector3d::Zero();
    double den = 0;
    grid.around(x, [&](int i) {
      if ((x - pts[i]).squaredNorm() > h2) return;
      num += w[i] * pts[i];
      den += w[i];
    });
    if (!(den > 0)) return x;
    const Eigen::Vector3d next = num / den;
    const double moved = (next - x).norm();
    x = next;
    if (moved < 1e-4) break;  // 0.1 mm: far below any position the detector reports
  }
  return x;
}

// The flat kernel can leave a weak mode between two people (votes of both overlapping there): a
// mode within one bandwidth of a heavier one is not separable from it at this bandwidth, so its
// votes join the heavier one. Modes come out heaviest first.
std::vector<Mode> absorb_weak_neighbours(std::vector<Mode> modes, const std::vector<double>& w, double h) {
  for (Mode& m : modes)
    for (int i : m.members) m.mass += w[i];
  std::vector<size_t> order(modes.size());
  for (size_t m = 0; m < order.size(); ++m) order[m] = m;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return modes[a].mass > modes[b].mass; });
  std::vector<Mode> kept;
  for (size_t m : order) {
    Mode* host = nullptr;
    for (Mode& k : kept)
      if ((k.position - modes[m].position).norm() < h) {
        host = &k;
        break;
      }
    if (host == nullptr) kept.push_back(std::move(modes[m]));
    else {
      host->members.insert(host->members.end(), modes[m].members.begin(), modes[m].members.end());
      host->mass += modes[m].mass;
    }
  }
  return kept;
}

}  // namespace

std::vector<Mode> mean_shift(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& weights,
                             double bandwidth_m) {
  std::vector<Mode> modes;
  if (points.empty()) return modes;
  const Grid grid(points, bandwidth_m);
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d m = ascend(points[i], points, weights, grid, bandwidth_m);
    // Ascents that end within half a bandwidth of each other found the same mode.
    Mode* same = nullptr;
    for (Mode& existing : modes)
      if ((existing.position - m).norm() < 0.5 * bandwidth_m) same = &existing;
    if (same == nullptr) {
      modes.push_back({m, {}});
      same = &modes.back();
    }
    same->members.push_back(static_cast<int>(i));
  }
  return absorb_weak_neighbours(std::move(modes), weights, bandwidth_m);
}

}  // namespace vkp::rdsf
