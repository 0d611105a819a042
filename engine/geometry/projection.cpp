#include "engine/geometry/projection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace vkp {

namespace {

using Vec3 = Eigen::Vector3d;

// Nothing closer than 1 cm is imaged (depth sensors start at 0.3-0.5 m); cutting there keeps a
// box that reaches behind the camera finite instead of flipping through z = 0.
constexpr double kNearPlaneM = 0.01;
// Segments per edge when the lens is distorted: a straight edge images as a curve, and at
// 8 samples its bow is within a small fraction of a pixel for depth-camera lenses.
constexpr int kDistortedEdgeSamples = 8;

struct Segment {
  Vec3 a, b;
};

// The unit-normal form of the plane (callers may pass a scaled one).
FloorPlane unit_plane(const FloorPlane& g) {
  FloorPlane u;
  u.coeffs = g.coeffs / g.coeffs.head<3>().norm();
  return u;
}

// The part of ab in front of the near plane.
std::optional<Segment> clip_to_near(Vec3 a, Vec3 b) {
  if (a.z() < kNearPlaneM && b.z() < kNearPlaneM) return std::nullopt;
  if (a.z() < kNearPlaneM) a += (b - a) * ((kNearPlaneM - a.z()) / (b.z() - a.z()));
  if (b.z() < kNearPlaneM) b += (a - b) * ((kNearPlaneM - b.z()) / (a.z() - b.z()));
  return Segment{a, b};
}

// OpenCV's radial factor r·(1 + k1 r² + k2 r⁴ + k3 r⁶) stops growing at some normalised radius and
// beyond it folds points from far outside the field of view back into the picture. The first
// radius where its derivative reaches zero (infinity when it never does within r = 10, i.e. 84°).
double fold_radius(const PinholeCamera& camera) {
  if (!camera.distortion() || !camera.distortion()->any()) return std::numeric_limits<double>::infinity();
  const Distortion& d = *camera.distortion();
  for (double r = 0.01; r < 10; r += 0.01) {
    const double r2 = r * r;
    if (1 + r2 * (3 * d.k1 + r2 * (5 * d.k2 + r2 * 7 * d.k3)) <= 0) return r - 0.01;
  }
  return std::numeric_limits<double>::infinity();
}

// A point past the fold is imaged as the point at the fold radius in its direction: that pixel
// lies outside any sensibly calibrated image, which is all the clipping after it needs.
Eigen::Vector2d project_in_front(const PinholeCamera& camera, double fold_r, const Vec3& p) {
  const Eigen::Vector2d n(p.x() / p.z(), p.y() / p.z());
  const double r = n.norm();
  const Eigen::Vector2d m = r > fold_r ? Eigen::Vector2d(n * (fold_r / r)) : n;
  return *camera.project(Vec3(m.x(), m.y(), 1.0));
}

std::optional<ImageBox> clip_to_image(double u0, double v0, double u1, double v1, int width, int height) {
  u0 = std::max(u0, 0.0);
  v0 = std::max(v0, 0.0);
  u1 = std::min(u1, static_cast<double>(width));
  v1 = std::min(v1, static_cast<double>(height));
  if (!(u1 > u0 && v1 > v0)) return std::nullopt;
  return ImageBox{u0, v0, u1 - u0, v1 - v0};
}

// The clipped image bounding box of a polytope given by its edges (camera frame). The image of a
// convex polytope cut by the near plane is bounded by the images of its edges' remaining parts.
std::optional<ImageBox> bound_edges(const PinholeCamera& camera, const std::vector<Segment>& edges) {
  const bool distorted = camera.distortion() && camera.distortion()->any();
  const int samples = distorted ? kDistortedEdgeSamples : 1;
  const double fold_r = fold_radius(camera);
  double u0 = std::numeric_limits<double>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
  bool any = false;
  for (const Segment& e : edges) {
    const auto s = clip_to_near(e.a, e.b);
    if (!s) continue;
    any = true;
    for (int i = 0; i <= samples; ++i) {
      const Eigen::Vector2d px = project_in_front(camera, fold_r, s->a + (s->b - s->a) * (double(i) / samples));
      u0 = std::min(u0, px.x());
      v0 = std::min(v0, px.y());
      u1 = std::max(u1, px.x());
      v1 = std::max(v1, px.y());
    }
  }
  if (!any) return std::nullopt;
  return clip_to_image(u0, v0, u1, v1, camera.width(), camera.height());
}

}  // namespace

Pose floor_to_camera(const FloorPlane& ground) {
  const FloorPlane g = unit_plane(ground);
  const Vec3 up = g.normal();
  Vec3 forward = Vec3::UnitZ() - up.z() * up;  // the optical axis, flattened onto the floor
  if (forward.norm() < 1e-9) forward = -Vec3::UnitY() + up.y() * up;  // straight down: image up
  forward.normalize();
  Pose p;
  p.rotation.col(0) = forward.cross(up);
  p.rotation.col(1) = forward;
  p.rotation.col(2) = up;
  p.translation = g.project(Vec3::Zero());
  return p;
}

std::optional<ImageBox> project_box(const PinholeCamera& camera, const Pose& floor_to_camera, const FloorBox& box) {
  std::array<Vec3, 8> corner;
  for (int i = 0; i < 8; ++i)  // bit 0: x, bit 1: y, bit 2: z at max
    corner[i] = floor_to_camera.apply(Vec3(i & 1 ? box.max.x() : box.min.x(), i & 2 ? box.max.y() : box.min.y(),
                                           i & 4 ? box.max.z() : box.min.z()));
  std::vector<Segment> edges;
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if ((i & bit) == 0) edges.push_back({corner[i], corner[i | bit]});
  return bound_edges(camera, edges);
}

std::array<Vec3, 4> window_corners(const FloorPlane& ground, const Vec3& floor_point, double width_m,
                                   double height_m) {
  const FloorPlane g = unit_plane(ground);
  const Vec3 up = g.normal();
  const Vec3 foot = g.project(floor_point);
  const Vec3 away = foot - g.project(Vec3::Zero());  // along the floor, from the camera's foot
  // Right as the camera sees it; a window right below the camera faces the floor frame's y.
  const Vec3 right =
      away.norm() < 1e-9 ? Vec3(floor_to_camera(g).rotation.col(0)) : Vec3(away.normalized().cross(up));
  const Vec3 half = 0.5 * width_m * right, rise = height_m * up;
  return {foot - half, foot + half, foot + half + rise, foot - half + rise};
}

std::optional<ImageBox> project_window(const PinholeCamera& camera, const FloorPlane& ground,
                                       const Vec3& floor_point, double width_m, double height_m) {
  const auto c = window_corners(ground, floor_point, width_m, height_m);
  return bound_edges(camera, {{c[0], c[1]}, {c[1], c[2]}, {c[2], c[3]}, {c[3], c[0]}});
}

}  // namespace vkp
