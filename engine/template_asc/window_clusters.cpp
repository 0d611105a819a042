#include "engine/template_asc/window_clusters.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <Eigen/Core>

namespace vkp::tmpl {

namespace {

// The neighbourhood's half sizes around a point of height h, as fractions of h.
constexpr double kAcross = 0.25, kAlong = 0.125, kScale = 0.25;

Eigen::Vector3d point_of(const TemplateWindow& w) { return {w.x + 0.5 * w.w, w.y + 0.5 * w.h, static_cast<double>(w.h)}; }

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& p, double shrink) {
  const double h = a.z();
  return std::abs(p.x() - a.x()) <= shrink * kAcross * h && std::abs(p.y() - a.y()) <= shrink * kAlong * h &&
         std::abs(p.z() - a.z()) <= shrink * kScale * h;
}

// The points bucketed by centre in square cells, so that an ascent visits only the cells its
// neighbourhood overlaps instead of every window (a full scan gives tens of thousands).
struct Grid {
  static constexpr double kCell = 16;
  std::unordered_map<int64_t, std::vector<int>> cells;
  static int64_t key(int64_t cx, int64_t cy) { return (cx << 32) ^ (cy & 0xffffffff); }
  explicit Grid(const std::vector<Eigen::Vector3d>& pts) {
    for (size_t i = 0; i < pts.size(); ++i)
      cells[key(static_cast<int64_t>(std::floor(pts[i].x() / kCell)), static_cast<int64_t>(std::floor(pts[i].y() / kCell)))]
          .push_back(static_cast<int>(i));
  }
  template <class F>
  void around(const Eigen::Vector3d& a, F&& visit) const {
    const double rx = kAcross * a.z(), ry = kAlong * a.z();
    for (int64_t cx = static_cast<int64_t>(std::floor((a.x() - rx) / kCell)); cx * kCell <= a.x() + rx; ++cx)
      for (int64_t cy = static_cast<int64_t>(std::floor((a.y() - ry) / kCell)); cy * kCell <= a.y() + ry; ++cy) {
        const auto it = cells.find(key(cx, cy));
        if (it != cells.end())
          for (int i : it->second) visit(i);
      }
  }
};

Eigen::Vector3d ascend(Eigen::Vector3d x, const std::vector<Eigen::Vector3d>& pts, const Grid& grid) {
  for (int iter = 0; iter < 50; ++iter) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    grid.around(x, [&](int i) {
      if (near(x, pts[i], 1.0)) sum += pts[i], ++n;
    });
    if (n == 0) return x;
    const Eigen::Vector3d next = sum / n;
    const bool settled = (next - x).norm() < 0.1;
    x = next;
    if (settled) break;
  }
  return x;
}

}  // namespace

std::vector<WindowCluster> cluster_windows(const std::vector<TemplateWindow>& windows) {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(windows.size());
  for (const TemplateWindow& w : windows) pts.push_back(point_of(w));
  const Grid grid(pts);
  std::vector<Eigen::Vector3d> modes;
  std::vector<WindowCluster> clusters;
  // Modes bucketed too: a full scan can leave thousands of them.
  std::unordered_map<int64_t, std::vector<int>> mode_cells;
  for (size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d m = ascend(pts[i], pts, grid);
    const int64_t cx = static_cast<int64_t>(std::floor(m.x() / Grid::kCell)),
                  cy = static_cast<int64_t>(std::floor(m.y() / Grid::kCell));
    int found = -1;
    // A mode up to a quarter taller than m may take m within half its neighbourhood.
    const int64_t reach =
        1 + static_cast<int64_t>(std::ceil(0.5 * kAcross * m.z() / (1 - 0.5 * kScale) / Grid::kCell));
    for (int64_t dx = -reach; dx <= reach && found < 0; ++dx)
      for (int64_t dy = -reach; dy <= reach && found < 0; ++dy) {
        const auto it = mode_cells.find(Grid::key(cx + dx, cy + dy));
        if (it == mode_cells.end()) continue;
        for (int k : it->second)
          if (near(modes[k], m, 0.5)) {
            found = k;
            break;
          }
      }
    if (found < 0) {
      found = static_cast<int>(modes.size());
      modes.push_back(m);
      clusters.emplace_back();
      mode_cells[Grid::key(cx, cy)].push_back(found);
    }
    clusters[found].members.push_back(static_cast<int>(i));
  }
  for (WindowCluster& c : clusters) {
    // The mean edges, rounded: inside every member's image as each member is.
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    for (int i : c.members)
      x0 += windows[i].x, y0 += windows[i].y, x1 += windows[i].x + windows[i].w, y1 += windows[i].y + windows[i].h;
    const double n = static_cast<double>(c.members.size());
    const int32_t left = static_cast<int32_t>(std::lround(x0 / n)), top = static_cast<int32_t>(std::lround(y0 / n));
    c.box = {left, top, static_cast<int32_t>(std::lround(x1 / n)) - left, static_cast<int32_t>(std::lround(y1 / n)) - top};
  }
  return clusters;
}

}  // namespace vkp::tmpl
