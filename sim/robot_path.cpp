#include "sim/robot_path.h"

#include <algorithm>
#include <cmath>

namespace vkp::sim {

namespace {

double angle_at(const RobotPath& p, double t) { return p.phase + p.rate * t; }

// Distance from a point to an axis-aligned rectangle in the floor plane (0 inside).
double distance_to(const Eigen::Vector2d& q, const Aabb& box) {
  const double dx = std::max({box.lo.x() - q.x(), 0.0, q.x() - box.hi.x()});
  const double dy = std::max({box.lo.y() - q.y(), 0.0, q.y() - box.hi.y()});
  return std::hypot(dx, dy);
}

// The path's samples over one lap, about every 2 cm of the long side.
std::vector<Eigen::Vector2d> lap(const RobotPath& p) {
  const int n = 64 + static_cast<int>(2 * M_PI * std::max(p.radius_x, p.radius_y) / 0.02);
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    out.push_back(p.centre + Eigen::Vector2d(p.radius_x * std::cos(a), p.radius_y * std::sin(a)));
  }
  return out;
}

}  // namespace

Eigen::Vector2d path_position(const RobotPath& p, double t) {
  const double a = angle_at(p, t);
  return p.centre + Eigen::Vector2d(p.radius_x * std::cos(a), p.radius_y * std::sin(a));
}

Eigen::Vector2d path_velocity(const RobotPath& p, double t) {
  const double a = angle_at(p, t);
  return p.rate * Eigen::Vector2d(-p.radius_x * std::sin(a), p.radius_y * std::cos(a));
}

double path_heading(const RobotPath& p, double t) {
  const Eigen::Vector2d v = path_velocity(p, t);
  return std::atan2(v.y(), v.x());
}

double path_clearance(const RobotPath& p, const Scene& scene) {
  double nearest = 1e9;
  const std::vector<Eigen::Vector2d> points = lap(p);
  for (const Primitive& prim : scene.prims) {
    const Aabb box = bounds(prim);
    if (box.infinite || prim.owner >= 0 || box.hi.z() < 0.1) continue;
    for (const auto& q : points) nearest = std::min(nearest, distance_to(q, box));
  }
  return nearest;
}

double path_distance(const RobotPath& p, const Eigen::Vector2d& point) {
  double nearest = 1e9;
  for (const auto& q : lap(p)) nearest = std::min(nearest, (q - point).norm());
  return nearest;
}

Eigen::Vector2d step_aside(const Eigen::Vector2d& position, const Eigen::Vector2d& robot, double radius) {
  const Eigen::Vector2d away = position - robot;
  const double d = away.norm();
  if (d >= radius) return position;
  return robot + radius * (d > 1e-9 ? Eigen::Vector2d(away / d) : Eigen::Vector2d::UnitX());
}

}  // namespace vkp::sim
