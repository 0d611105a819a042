#include "engine/kernels/plan_view_layout.h"

#include <bit>
#include <cmath>
#include <string>

#include "engine/core/error.h"

namespace vkp {

void PlanViewGrid::validate() const {
  require(columns >= 1 && columns <= kMaxImageSide && rows >= 1 && rows <= kMaxImageSide,
          "plan-view grid: columns and rows must be 1.." + std::to_string(kMaxImageSide) + ", got " +
              std::to_string(columns) + "x" + std::to_string(rows));
  require(cell_m >= 0.005f && cell_m <= 1.0f,
          "plan-view grid: cell_m must be 0.005..1 m, got " + std::to_string(cell_m));
  require(std::isfinite(x0_m) && std::isfinite(z0_m), "plan-view grid: the corner must be finite");
}

double plan_view_weight_scale(const ImageShape& image, double fx, double fy, double max_depth_m) {
  const double widest = max_depth_m * max_depth_m / (fx * fy);  // m^2 of one reading at max depth
  return std::ldexp(1.0, 31) / (widest * static_cast<double>(image.pixels()));
}

namespace {

// A reading is a positive, normal, finite float, tested on the bits as the shader must.
bool is_reading(float z) {
  const uint32_t u = std::bit_cast<uint32_t>(z);
  const uint32_t e = (u >> 23) & 0xffu;
  return (u >> 31) == 0 && e != 0 && e != 0xffu;
}

// r0 * x + r1 * y + r2 * z + t, added left to right as the shader does.
float row_dot(const float* r, float x, float y, float z, float t) {
  const float a = r[0] * x;
  const float b = r[1] * y;
  const float c = r[2] * z;
  return ((a + b) + c) + t;
}

}  // namespace

bool plan_view_point(int u, int v, float z, const PlanViewParams& p, PlanViewPoint& out) {
  if (!is_reading(z) || !(z <= p.max_depth_m)) return false;
  const float x = ((static_cast<float>(u) - p.cx) * p.inv_fx) * z;
  const float y = ((static_cast<float>(v) - p.cy) * p.inv_fy) * z;
  const float* r = p.rotation.data();
  out.across = row_dot(r, x, y, z, p.translation[0]);
  out.height = row_dot(r + 3, x, y, z, p.translation[1]);
  out.forward = row_dot(r + 6, x, y, z, p.translation[2]);
  return true;
}

bool plan_view_cell(int u, int v, float z, const PlanViewParams& p, uint32_t& cell, uint32_t& weight) {
  PlanViewPoint q;
  if (!plan_view_point(u, v, z, p, q)) return false;
  if (!(q.height >= p.min_height_m) || !(q.height < p.max_height_m)) return false;
  const float inv_cell = p.grid.inv_cell();
  const float fc = std::floor((q.across - p.grid.x0_m) * inv_cell);
  const float fr = std::floor((q.forward - p.grid.z0_m) * inv_cell);
  if (!(fc >= 0.0f) || !(fr >= 0.0f) || !(fc < static_cast<float>(p.grid.columns)) ||
      !(fr < static_cast<float>(p.grid.rows)))
    return false;
  cell = static_cast<uint32_t>(fr) * static_cast<uint32_t>(p.grid.columns) + static_cast<uint32_t>(fc);
  weight = static_cast<uint32_t>(std::floor((z * z) * p.area_scale + 0.5f));
  return true;
}

}  // namespace vkp
