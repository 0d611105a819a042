#include "sim/primitives.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace vkp::sim {

namespace {

constexpr double kEps = 1e-6;

// The entry point of a solid; a ray starting inside one (t0 behind, t1 ahead) sees nothing of
// it, as a camera never sits inside an object.
double nearest_positive(double t0) { return t0 > kEps ? t0 : kNoHit; }

double hit_plane(const Primitive& p, const Ray& r) {
  const double denom = p.a.dot(r.dir);
  if (denom >= 0) return kNoHit;
  const double t = -(p.a.dot(r.origin) + p.radius) / denom;
  return t > kEps ? t : kNoHit;
}

double hit_box(const Primitive& p, const Ray& r) {
  const Eigen::Vector3d o = p.rotation.transpose() * (r.origin - p.a);
  const Eigen::Vector3d d = p.rotation.transpose() * r.dir;
  double t_near = -kNoHit, t_far = kNoHit;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > p.b[i]) return kNoHit;
      continue;
    }
    double t0 = (-p.b[i] - o[i]) / d[i], t1 = (p.b[i] - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return kNoHit;
  }
  return nearest_positive(t_near);
}

double hit_ellipsoid(const Primitive& p, const Ray& r) {
  const Eigen::Vector3d o = (p.rotation.transpose() * (r.origin - p.a)).cwiseQuotient(p.b);
  const Eigen::Vector3d d = (p.rotation.transpose() * r.dir).cwiseQuotient(p.b);
  const double a = d.dot(d), b = o.dot(d), c = o.dot(o) - 1.0;
  const double disc = b * b - a * c;
  if (disc < 0) return kNoHit;
  const double s = std::sqrt(disc);
  return nearest_positive((-b - s) / a);
}

// Sphere of radius r at c: the capsule's end caps.
double hit_sphere(const Eigen::Vector3d& c, double radius, const Ray& r) {
  const Eigen::Vector3d oc = r.origin - c;
  const double b = oc.dot(r.dir), cc = oc.dot(oc) - radius * radius;
  const double h = b * b - cc;
  if (h < 0) return kNoHit;
  return nearest_positive(-b - std::sqrt(h));
}

double hit_capsule(const Primitive& p, const Ray& r) {
  // The infinite cylinder around the axis first; outside the segment, the nearer end sphere.
  const Eigen::Vector3d ba = p.b - p.a, oa = r.origin - p.a;
  const double baba = ba.dot(ba), bard = ba.dot(r.dir), baoa = ba.dot(oa);
  const double k2 = baba - bard * bard;
  if (k2 > 1e-12) {
    const double k1 = baba * r.dir.dot(oa) - baoa * bard;
    const double k0 = baba * oa.dot(oa) - baoa * baoa - p.radius * p.radius * baba;
    const double h = k1 * k1 - k2 * k0;
    if (h < 0) return kNoHit;
    const double t = (-k1 - std::sqrt(h)) / k2;
    const double y = baoa + t * bard;
    if (y > 0 && y < baba) return t > kEps ? t : kNoHit;
  }
  return std::min(hit_sphere(p.a, p.radius, r), hit_sphere(p.b, p.radius, r));
}

double hit_cylinder(const Primitive& p, const Ray& r) {
  const Eigen::Vector3d ba = p.b - p.a, oc = r.origin - p.a;
  const double baba = ba.dot(ba), bard = ba.dot(r.dir), baoc = ba.dot(oc);
  const double k2 = baba - bard * bard;
  const double k1 = baba * oc.dot(r.dir) - baoc * bard;
  const double k0 = baba * oc.dot(oc) - baoc * baoc - p.radius * p.radius * baba;
  double best = kNoHit;
  if (k2 > 1e-12) {
    const double h = k1 * k1 - k2 * k0;
    if (h < 0) return kNoHit;
    const double t = (-k1 - std::sqrt(h)) / k2;
    const double y = baoc + t * bard;
    if (y > 0 && y < baba && t > kEps) return t;
  }
  // The caps: discs at both ends.
  if (std::abs(bard) > 1e-12) {
    for (double end : {0.0, baba}) {
      const double t = (end - baoc) / bard;
      if (t <= kEps || t >= best) continue;
      const Eigen::Vector3d q = oc + t * r.dir - ba * (end / baba);
      if (q.squaredNorm() <= p.radius * p.radius) best = t;
    }
  }
  return best;
}

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& q) {
  const Eigen::Vector3d ba = b - a;
  const double s = std::clamp((q - a).dot(ba) / ba.dot(ba), 0.0, 1.0);
  return a + s * ba;
}

}  // namespace

Primitive make_plane(const Eigen::Vector3d& normal, double offset) {
  Primitive p;
  p.shape = Shape::kPlane;
  p.a = normal.normalized();
  p.radius = offset;
  return p;
}

Primitive make_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double yaw) {
  Primitive p;
  p.shape = Shape::kBox;
  p.a = centre;
  p.b = half;
  p.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

Primitive make_capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  Primitive p;
  p.shape = Shape::kCapsule;
  p.a = a;
  p.b = b;
  p.radius = radius;
  return p;
}

Primitive make_ellipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& radii, const Eigen::Matrix3d& rotation) {
  Primitive p;
  p.shape = Shape::kEllipsoid;
  p.a = centre;
  p.b = radii;
  p.rotation = rotation;
  return p;
}

Primitive make_cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  Primitive p = make_capsule(a, b, radius);
  p.shape = Shape::kCylinder;
  return p;
}

double intersect(const Primitive& p, const Ray& ray) {
  switch (p.shape) {
    case Shape::kPlane: return hit_plane(p, ray);
    case Shape::kBox: return hit_box(p, ray);
    case Shape::kCapsule: return hit_capsule(p, ray);
    case Shape::kEllipsoid: return hit_ellipsoid(p, ray);
    case Shape::kCylinder: return hit_cylinder(p, ray);
  }
  return kNoHit;
}

Eigen::Vector3d normal_at(const Primitive& p, const Eigen::Vector3d& q) {
  switch (p.shape) {
    case Shape::kPlane: return p.a;
    case Shape::kBox: {
      const Eigen::Vector3d l = p.rotation.transpose() * (q - p.a);
      int axis = 0;
      double best = -1;
      for (int i = 0; i < 3; ++i) {
        const double f = std::abs(l[i]) / p.b[i];
        if (f > best) best = f, axis = i;
      }
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = l[axis] >= 0 ? 1 : -1;
      return p.rotation * n;
    }
    case Shape::kCapsule: return (q - closest_on_segment(p.a, p.b, q)).normalized();
    case Shape::kEllipsoid: {
      const Eigen::Vector3d l = p.rotation.transpose() * (q - p.a);
      return (p.rotation * l.cwiseQuotient(p.b.cwiseProduct(p.b))).normalized();
    }
    case Shape::kCylinder: {
      const Eigen::Vector3d axis = (p.b - p.a).normalized();
      const double s = (q - p.a).dot(axis), len = (p.b - p.a).norm();
      const Eigen::Vector3d radial = q - p.a - s * axis;
      // On a cap when the point is nearer the cap plane than the side (relative to the radius).
      if (s < 1e-4 && radial.norm() < p.radius * (1 - 1e-4)) return -axis;
      if (s > len - 1e-4 && radial.norm() < p.radius * (1 - 1e-4)) return axis;
      return radial.normalized();
    }
  }
  return Eigen::Vector3d::UnitZ();
}

Eigen::Vector3d local_point(const Primitive& p, const Eigen::Vector3d& q) {
  switch (p.shape) {
    case Shape::kPlane: return q;
    case Shape::kBox:
    case Shape::kEllipsoid: return p.rotation.transpose() * (q - p.a);
    case Shape::kCapsule:
    case Shape::kCylinder: return q - p.a;
  }
  return q;
}

Aabb bounds(const Primitive& p) {
  switch (p.shape) {
    case Shape::kPlane: return {Eigen::Vector3d::Constant(-1e9), Eigen::Vector3d::Constant(1e9), true};
    case Shape::kBox:
    case Shape::kEllipsoid: {
      // |R| * half extents bounds a rotated box (and the box around an ellipsoid).
      const Eigen::Vector3d e = p.rotation.cwiseAbs() * p.b;
      return {p.a - e, p.a + e, false};
    }
    case Shape::kCapsule:
    case Shape::kCylinder: {
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(p.radius);
      return {p.a.cwiseMin(p.b) - r, p.a.cwiseMax(p.b) + r, false};
    }
  }
  return {};
}

Aabb merge(const Aabb& x, const Aabb& y) {
  return {x.lo.cwiseMin(y.lo), x.hi.cwiseMax(y.hi), x.infinite || y.infinite};
}

}  // namespace vkp::sim
