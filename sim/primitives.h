// The analytic shapes scenes are made of, in the world frame (metres, z up, floor at z = 0), and
// their ray intersections. Ray casting against a few hundred of these is exact (no meshes, no
// aliasing of thin limbs beyond the pixel grid) and fast enough for hundreds of frames a minute.
#pragma once
#include <limits>

#include <Eigen/Core>

namespace vkp::sim {

enum class Shape : unsigned char { kPlane, kBox, kCapsule, kEllipsoid, kCylinder };

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d dir;  // unit length
};

struct Primitive {
  Shape shape = Shape::kBox;
  // plane: unit normal (the visible side); box/ellipsoid: centre; capsule/cylinder: first end
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  // box: half extents; ellipsoid: radii (local axes); capsule/cylinder: second end
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // box/ellipsoid: world <- local
  double radius = 0;  // capsule/cylinder radius; plane: offset d of n·x + d = 0
  int material = 0;
  int owner = -1;  // index into Scene::people, -1 for the scene itself
};

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

Primitive make_plane(const Eigen::Vector3d& normal, double offset);  // normal·x + offset = 0
Primitive make_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double yaw = 0);
Primitive make_capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);
Primitive make_ellipsoid(const Eigen::Vector3d& centre, const Eigen::Vector3d& radii,
                         const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());
Primitive make_cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);

// Distance along the ray to the first surface point in front of its origin (t > 1e-6), or
// kNoHit. Planes are one-sided: seen only from the side their normal points to, so a room is
// its six inward-facing planes.
double intersect(const Primitive& p, const Ray& ray);

// Unit outward normal at a surface point.
Eigen::Vector3d normal_at(const Primitive& p, const Eigen::Vector3d& point);

// The point in the primitive's own frame: textures are painted there, so they move with the body.
Eigen::Vector3d local_point(const Primitive& p, const Eigen::Vector3d& point);

struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  bool infinite = false;  // planes
};
Aabb bounds(const Primitive& p);
Aabb merge(const Aabb& x, const Aabb& y);

}  // namespace vkp::sim
