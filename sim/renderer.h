// Per-pixel ray casting of a scene into one camera: for every pixel the nearest surface, its
// depth, world point and normal (a G-buffer) from which each sensor model makes its image.
// Primitives are culled by their projected bounds per 16x16 tile, so a pixel tests only the few
// primitives that can cover it.
#pragma once
#include <vector>

#include <Eigen/Core>

#include <vkpeople/geometry.hpp>
#include "sim/scene.h"

namespace vkp::sim {

struct View {
  Intrinsics k;
  Pose camera_to_world;  // p_world = rotation * p_camera + translation

  Eigen::Vector3d position() const { return camera_to_world.translation; }
};

struct GBuffer {
  int width = 0, height = 0;
  std::vector<float> depth;            // z in the camera frame (m), 0 where nothing was hit
  std::vector<int> prim;               // index into Scene::prims, -1 where nothing was hit
  std::vector<Eigen::Vector3f> point;  // world frame
  std::vector<Eigen::Vector3f> normal; // world frame, unit
  std::vector<float> cos_incidence;    // cosine between the viewing ray and the normal

  size_t index(int u, int v) const { return static_cast<size_t>(v) * width + u; }
};

// The material of the surface seen at pixel i (which must have hit something: prim[i] >= 0).
inline const Material& material_at(const Scene& scene, const GBuffer& g, size_t i) {
  return scene.materials[scene.prims[g.prim[i]].material];
}

// The ray of pixel (u, v) (pixel centres at integer coordinates, as PinholeCamera::project).
struct PixelRay {
  Eigen::Vector3d dir;  // world frame, unit
  double z_per_t;       // depth gained per metre along the ray
};
PixelRay pixel_ray(const View& view, double u, double v);

GBuffer render(const Scene& scene, const View& view);

// The pixels primitives [first, end) cover on their own, ignoring everything else in the scene:
// what a person would cover if nothing stood in front of it.
struct Coverage {
  int pixels = 0;
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;  // inclusive bounding box of the covered pixels
};
Coverage coverage_alone(const Scene& scene, const View& view, int first, int end);

}  // namespace vkp::sim
