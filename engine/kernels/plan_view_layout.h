// The plan-view density image of seed 004 (eqs. 1-2) as the plan_view_density kernel computes it:
// every depth reading back-projected, moved into the floor frame, and, when its height lies in a
// band, added to the grid cell below it with the weight that undoes the fall of point density with
// range. The weight of a reading at depth z is the area its pixel covers on a surface facing the
// camera, z^2 / (fx fy): 1 / D_z of eq. 1 per point, so a cell holds the square metres of surface
// seen above it, whatever the distance. Counts are integers (area x weight_scale, rounded per
// reading), so the two backends' sums agree exactly in any order.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

#include "engine/kernels/image_layout.h"

namespace vkp {

// The floor frame: x across the view (the camera's x, levelled), y up (the floor's normal), z
// forward (the optical axis, levelled); the origin is the floor point below the camera.
// Cell (column c, row r) covers x in [x0 + c cell, x0 + (c+1) cell), z in [z0 + r cell, ...);
// it is word r * columns + c.
struct PlanViewGrid {
  int columns = 0;
  int rows = 0;
  float cell_m = 0.05f;
  float x0_m = 0.0f;
  float z0_m = 0.0f;

  size_t cells() const { return static_cast<size_t>(columns) * static_cast<size_t>(rows); }
  size_t bytes() const { return cells() * 4; }
  // What both backends multiply by instead of dividing by cell_m (a shader's division is not
  // rounded correctly; this one is computed once, on the host).
  float inv_cell() const { return 1.0f / cell_m; }
  // Throws Error unless 1 <= columns, rows <= kMaxImageSide and cell_m is in [0.005, 1] m.
  void validate() const;
};

struct PlanViewParams {
  ImageShape image;
  // p_floor = rotation * p_camera + translation, rotation row-major.
  std::array<float, 9> rotation{};
  std::array<float, 3> translation{};
  // Back-projection: x = (u - cx) * inv_fx * z, y = (v - cy) * inv_fy * z (pixel centres at
  // integer u, v, as the rest of the engine).
  float inv_fx = 0, inv_fy = 0, cx = 0, cy = 0;
  float min_height_m = 0.1f;  // band of heights above the floor that count: [min, max)
  float max_height_m = 2.3f;
  float max_depth_m = 10.0f;  // readings farther than this do not count
  // Counts per square metre (plan_view_weight_scale). A reading adds floor(z * z * area_scale +
  // 0.5) to its cell, area_scale = inv_fx * inv_fy * weight_scale rounded once to float on the
  // host, so both backends multiply by the same number.
  double weight_scale = 0;
  float area_scale = 0;
  PlanViewGrid grid;
};

// The largest weight_scale (counts per square metre) whose sums cannot wrap 32 bits: every
// reading of the image at max_depth_m in one cell stays below 2^31.
double plan_view_weight_scale(const ImageShape& image, double fx, double fy, double max_depth_m);

// A reading in the floor frame: across the view, height above the floor, forward.
struct PlanViewPoint {
  float across = 0, height = 0, forward = 0;
};
// False when z is no reading or farther than max_depth_m.
bool plan_view_point(int u, int v, float z, const PlanViewParams& p, PlanViewPoint& out);

// Where one reading lands: its cell (word index) and weight, or false when it does not count
// (no reading, farther than max_depth_m, outside the band or the grid). The arithmetic, in this
// order and without fused multiply-adds, is the shader's (shaders/plan_view_density.comp), and the detector's on the host.
bool plan_view_cell(int u, int v, float z, const PlanViewParams& p, uint32_t& cell, uint32_t& weight);

// The density of a cell in square metres of surface, from its count.
inline double plan_view_area(uint32_t count, const PlanViewParams& p) {
  return static_cast<double>(count) / p.weight_scale;
}

}  // namespace vkp
