#include "engine/template_asc/window_clusters.h"

#include <cmath>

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

Eigen::Vector3d ascend(Eigen::Vector3d x, const std::vector<Eigen::Vector3d>& pts) {
  for (int iter = 0; iter < 50; ++iter) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (const Eigen::Vector3d& p : pts)
      if (near(x, p, 1.0)) sum += p, ++n;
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
  std::vector<Eigen::Vector3d> modes;
  std::vector<WindowCluster> clusters;
  for (size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d m = ascend(pts[i], pts);
    size_t k = 0;
    while (k < modes.size() && !near(modes[k], m, 0.5)) ++k;
    if (k == modes.size()) modes.push_back(m), clusters.emplace_back();
    clusters[k].members.push_back(static_cast<int>(i));
  }
  for (WindowCluster& c : clusters) {
    double x = 0, y = 0, w = 0, h = 0;
    for (int i : c.members) x += windows[i].x, y += windows[i].y, w += windows[i].w, h += windows[i].h;
    const double n = static_cast<double>(c.members.size());
    c.box = {static_cast<int32_t>(std::lround(x / n)), static_cast<int32_t>(std::lround(y / n)),
             static_cast<int32_t>(std::lround(w / n)), static_cast<int32_t>(std::lround(h / n))};
  }
  return clusters;
}

}  // namespace vkp::tmpl
