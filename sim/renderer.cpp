#include "sim/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace vkp::sim {

namespace {

constexpr int kTile = 16;

struct PixelRect {
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;  // inclusive; empty when u1 < u0
  bool empty() const { return u1 < u0 || v1 < v0; }
};

// Conservative image rectangle of a primitive: its world box's corners projected; anything
// reaching behind the camera may cover any pixel.
PixelRect screen_bounds(const Primitive& p, const View& view) {
  const int w = view.k.width, h = view.k.height;
  const PixelRect all{0, 0, w - 1, h - 1};
  const Aabb box = bounds(p);
  if (box.infinite) return all;
  const Eigen::Matrix3d Rt = view.camera_to_world.rotation.transpose();
  double umin = 1e30, umax = -1e30, vmin = 1e30, vmax = -1e30;
  int behind = 0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? box.hi.x() : box.lo.x(), (i & 2) ? box.hi.y() : box.lo.y(),
                                 (i & 4) ? box.hi.z() : box.lo.z());
    const Eigen::Vector3d c = Rt * (corner - view.camera_to_world.translation);
    if (c.z() < 0.02) {
      ++behind;
      continue;
    }
    const double u = view.k.fx * c.x() / c.z() + view.k.cx, v = view.k.fy * c.y() / c.z() + view.k.cy;
    umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  }
  if (behind == 8) return {};
  if (behind > 0) return all;
  PixelRect r{static_cast<int>(std::floor(umin)) - 1, static_cast<int>(std::floor(vmin)) - 1,
              static_cast<int>(std::ceil(umax)) + 1, static_cast<int>(std::ceil(vmax)) + 1};
  r.u0 = std::max(r.u0, 0), r.v0 = std::max(r.v0, 0), r.u1 = std::min(r.u1, w - 1), r.v1 = std::min(r.v1, h - 1);
  return r;
}

// For each tile, the primitives whose screen bounds touch it (offsets into one flat list).
struct TileLists {
  int tiles_x = 0, tiles_y = 0;
  std::vector<int> offsets, items;
  const int* begin(int tx, int ty) const { return items.data() + offsets[ty * tiles_x + tx]; }
  const int* end(int tx, int ty) const { return items.data() + offsets[ty * tiles_x + tx + 1]; }
};

TileLists build_tiles(const Scene& scene, const View& view, int first, int end) {
  TileLists t;
  t.tiles_x = (view.k.width + kTile - 1) / kTile;
  t.tiles_y = (view.k.height + kTile - 1) / kTile;
  std::vector<PixelRect> rects;
  std::vector<int> ids;
  for (int i = first; i < end; ++i) {
    const PixelRect r = screen_bounds(scene.prims[i], view);
    if (!r.empty()) rects.push_back(r), ids.push_back(i);
  }
  t.offsets.assign(static_cast<size_t>(t.tiles_x) * t.tiles_y + 1, 0);
  for (int ty = 0; ty < t.tiles_y; ++ty)
    for (int tx = 0; tx < t.tiles_x; ++tx) {
      const int u0 = tx * kTile, v0 = ty * kTile, u1 = u0 + kTile - 1, v1 = v0 + kTile - 1;
      for (size_t k = 0; k < rects.size(); ++k)
        if (rects[k].u0 <= u1 && rects[k].u1 >= u0 && rects[k].v0 <= v1 && rects[k].v1 >= v0)
          t.items.push_back(ids[k]);
      t.offsets[ty * t.tiles_x + tx + 1] = static_cast<int>(t.items.size());
    }
  return t;
}

struct Nearest {
  double t = kNoHit;
  int prim = -1;
};

Nearest cast(const Scene& scene, const Ray& ray, const int* first, const int* last) {
  Nearest n;
  for (const int* i = first; i != last; ++i) {
    const double t = intersect(scene.prims[*i], ray);
    if (t < n.t) n.t = t, n.prim = *i;
  }
  return n;
}

}  // namespace

PixelRay pixel_ray(const View& view, double u, double v) {
  const Eigen::Vector3d d((u - view.k.cx) / view.k.fx, (v - view.k.cy) / view.k.fy, 1.0);
  const double len = d.norm();
  return {view.camera_to_world.rotation * (d / len), 1.0 / len};
}

GBuffer render(const Scene& scene, const View& view) {
  GBuffer g;
  g.width = view.k.width;
  g.height = view.k.height;
  const size_t n = static_cast<size_t>(g.width) * g.height;
  g.depth.assign(n, 0.0f);
  g.prim.assign(n, -1);
  g.point.assign(n, Eigen::Vector3f::Zero());
  g.normal.assign(n, Eigen::Vector3f::Zero());
  g.cos_incidence.assign(n, 0.0f);
  const TileLists tiles = build_tiles(scene, view, 0, static_cast<int>(scene.prims.size()));
  const Eigen::Vector3d origin = view.position();
  for (int v = 0; v < g.height; ++v)
    for (int u = 0; u < g.width; ++u) {
      const PixelRay pr = pixel_ray(view, u, v);
      const Ray ray{origin, pr.dir};
      const Nearest hit = cast(scene, ray, tiles.begin(u / kTile, v / kTile), tiles.end(u / kTile, v / kTile));
      if (hit.prim < 0) continue;
      const size_t i = g.index(u, v);
      const Eigen::Vector3d p = origin + hit.t * pr.dir;
      const Eigen::Vector3d nrm = normal_at(scene.prims[hit.prim], p);
      g.depth[i] = static_cast<float>(hit.t * pr.z_per_t);
      g.prim[i] = hit.prim;
      g.point[i] = p.cast<float>();
      g.normal[i] = nrm.cast<float>();
      g.cos_incidence[i] = static_cast<float>(std::max(0.0, -nrm.dot(pr.dir)));
    }
  return g;
}

Coverage coverage_alone(const Scene& scene, const View& view, int first, int end) {
  Coverage c;
  PixelRect all;
  for (int i = first; i < end; ++i) {
    const PixelRect r = screen_bounds(scene.prims[i], view);
    if (r.empty()) continue;
    if (all.empty()) all = r;
    all.u0 = std::min(all.u0, r.u0), all.v0 = std::min(all.v0, r.v0);
    all.u1 = std::max(all.u1, r.u1), all.v1 = std::max(all.v1, r.v1);
  }
  if (all.empty()) return c;
  std::vector<int> ids;
  for (int i = first; i < end; ++i) ids.push_back(i);
  c.u0 = view.k.width, c.v0 = view.k.height;
  const Eigen::Vector3d origin = view.position();
  for (int v = all.v0; v <= all.v1; ++v)
    for (int u = all.u0; u <= all.u1; ++u) {
      const Ray ray{origin, pixel_ray(view, u, v).dir};
      if (cast(scene, ray, ids.data(), ids.data() + ids.size()).prim < 0) continue;
      ++c.pixels;
      c.u0 = std::min(c.u0, u), c.v0 = std::min(c.v0, v), c.u1 = std::max(c.u1, u), c.v1 = std::max(c.v1, v);
    }
  if (c.pixels == 0) c = Coverage{};
  return c;
}

}  // namespace vkp::sim
