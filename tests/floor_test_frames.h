// Depth frames with a known floor for the floor-plane tests: a real cloud re-rendered through a
// rotated camera, at other resolutions, with more noise, cropped; and ray-cast rooms (floor,
// walls, a box, a table) seen from known heights and tilts.
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vkpeople/frames.hpp>
#include "engine/geometry/depth_noise.h"
#include <vkpeople/geometry.hpp>

namespace vkp::test {

using Points = std::vector<Eigen::Vector3d>;

// A depth frame with the floor it shows.
struct FloorFrame {
  std::string name;
  DepthFrame frame;
  FloorPlane truth;
};

inline Points cloud_points(const OrganizedCloud& c) {
  Points p;
  for (std::size_t i = 0; i < c.z.size(); ++i)
    if (std::isfinite(c.x[i]) && std::isfinite(c.y[i]) && std::isfinite(c.z[i]) && c.z[i] > 0)
      p.emplace_back(c.x[i], c.y[i], c.z[i]);
  return p;
}

// The rotation that turns points of the original camera into points of a camera turned by
// tilt (positive: looking further down) and roll (about the optical axis).
inline Eigen::Matrix3d camera_turn(double tilt_deg, double roll_deg) {
  return (Eigen::AngleAxisd(roll_deg * M_PI / 180, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(tilt_deg * M_PI / 180, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline FloorPlane turned(const FloorPlane& g, const Eigen::Matrix3d& r) {
  FloorPlane out;
  out.coeffs << r * g.normal(), g.coeffs[3];  // rotation about the camera centre keeps its height
  return out;
}

// Points (already in the new camera's frame) imaged through k. A pixel shows the front surface
// (points within 3% + 5 cm of the nearest), and of those the point imaged nearest its centre, so
// that a coarser image does not pick the near edge of every pixel's footprint (which would lift
// a distant floor by centimetres).
inline DepthFrame render(const Points& pts, const Intrinsics& k, const std::string& source) {
  const std::size_t n = static_cast<std::size_t>(k.width) * k.height;
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity()), best_d2(n, 1e9);
  DepthFrame f;
  f.width = k.width;
  f.height = k.height;
  f.camera = k;
  f.source = source;
  f.depth_m.assign(n, std::numeric_limits<float>::quiet_NaN());
  auto pixel = [&](const Eigen::Vector3d& p, double& du, double& dv) -> long {
    if (p.z() <= 0) return -1;
    const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
    const long iu = std::lround(u), iv = std::lround(v);
    if (iu < 0 || iv < 0 || iu >= k.width || iv >= k.height) return -1;
    du = u - iu;
    dv = v - iv;
    return iv * k.width + iu;
  };
  double du, dv;
  for (const auto& p : pts)
    if (const long i = pixel(p, du, dv); i >= 0) nearest[i] = std::min(nearest[i], p.z());
  for (const auto& p : pts) {
    const long i = pixel(p, du, dv);
    if (i < 0 || p.z() > nearest[i] * 1.03 + 0.05 || du * du + dv * dv >= best_d2[i]) continue;
    best_d2[i] = du * du + dv * dv;
    f.depth_m[i] = static_cast<float>(p.z());
  }
  return f;
}

inline Points rotated(const Points& pts, const Eigen::Matrix3d& r) {
  Points out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(r * p);
  return out;
}

// Each point moved along its ray by Kinect-like axial noise (Nguyen et al. 2012, engine/geometry/depth_noise.h).
inline Points with_depth_noise(const Points& pts, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0, 1);
  const DepthNoiseModel noise;
  Points out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(p * ((p.z() + noise.sigma(p.z()) * unit(rng)) / p.z()));
  return out;
}

inline DepthFrame crop(const DepthFrame& f, int x0, int y0, int w, int h) {
  DepthFrame c;
  c.width = w;
  c.height = h;
  c.source = f.source + " crop";
  Intrinsics k = *f.camera;
  k.cx -= x0;
  k.cy -= y0;
  k.width = w;
  k.height = h;
  c.camera = k;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) c.depth_m.push_back(f.at(x, y));
  return c;
}

inline Intrinsics scaled(const Intrinsics& k, int width, int height) {
  const double sx = static_cast<double>(width) / k.width, sy = static_cast<double>(height) / k.height;
  // Pixel centres at integers: the image edge -0.5 maps to -0.5 at every scale.
  return {k.fx * sx, k.fy * sy, (k.cx + 0.5) * sx - 0.5, (k.cy + 0.5) * sy - 0.5, width, height};
}

// ---- Ray-cast rooms ---------------------------------------------------------------------
// World frame: z up, floor z = 0; the camera stands at (0, 0, height) looking along +y.

struct WorldBox {
  Eigen::Vector3d min, max;
};

struct Room {
  double camera_height = 1.5, tilt_deg = 0, roll_deg = 0;
  double back_wall_y = 6.0;                   // wall facing the camera
  std::optional<double> side_wall_x = 2.2;    // wall along the view, on the right
  std::optional<double> ceiling_z;            // none by default
  std::vector<WorldBox> boxes = {
      {{-1.4, 2.2, 0.0}, {-0.8, 2.8, 1.0}},    // a cupboard
      {{-0.4, 1.4, 0.72}, {0.6, 2.2, 0.75}},   // a table top at 0.75 m
  };
  double max_range_m = 8;                     // no reading beyond (a Kinect's useful range)
  uint64_t noise_seed = 1;                    // 0: no noise
};

// Camera-to-world rotation: level, the camera's x y z are the world's x, -z, y.
inline Eigen::Matrix3d room_camera_to_world(const Room& r) {
  Eigen::Matrix3d level;
  level << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return level * camera_turn(r.tilt_deg, r.roll_deg).transpose();
}

// Ray parameter of the nearest hit of o + t·d with an axis-aligned box (slabs), or infinity.
inline double hit_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const WorldBox& b) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.min[a] || o[a] > b.max[a]) return t1;
      continue;
    }
    double ta = (b.min[a] - o[a]) / d[a], tb = (b.max[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0 > 0 ? t0 : std::numeric_limits<double>::infinity();
}

inline double hit_plane(double origin, double dir, double at) {
  const double t = (at - origin) / dir;
  return dir != 0 && t > 0 ? t : std::numeric_limits<double>::infinity();
}

inline FloorFrame render_room(const Room& room, const Intrinsics& k, const std::string& name) {
  const Eigen::Matrix3d to_world = room_camera_to_world(room);
  const Eigen::Vector3d o(0, 0, room.camera_height);
  std::mt19937_64 rng(room.noise_seed);
  std::normal_distribution<double> unit(0, 1);
  const DepthNoiseModel noise;
  FloorFrame f;
  f.name = name;
  f.frame.width = k.width;
  f.frame.height = k.height;
  f.frame.camera = k;
  f.frame.source = name;
  f.frame.depth_m.resize(static_cast<std::size_t>(k.width) * k.height);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      // Camera ray with z = 1, so the ray parameter is the depth.
      const Eigen::Vector3d d = to_world * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1);
      double t = std::min(hit_plane(o.z(), d.z(), 0), hit_plane(o.y(), d.y(), room.back_wall_y));
      if (room.side_wall_x) t = std::min(t, hit_plane(o.x(), d.x(), *room.side_wall_x));
      if (room.ceiling_z) t = std::min(t, hit_plane(o.z(), d.z(), *room.ceiling_z));
      for (const WorldBox& b : room.boxes) t = std::min(t, hit_box(o, d, b));
      if (room.noise_seed != 0 && std::isfinite(t)) t += noise.sigma(t) * unit(rng);
      f.frame.depth_m[static_cast<std::size_t>(v) * k.width + u] =
          t > 0 && t <= room.max_range_m ? static_cast<float>(t) : std::numeric_limits<float>::quiet_NaN();
    }
  f.truth.coeffs << to_world.transpose() * Eigen::Vector3d::UnitZ(), room.camera_height;
  return f;
}

}  // namespace vkp::test
