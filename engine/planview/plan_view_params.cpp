#include "engine/planview/plan_view_params.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "engine/core/error.h"

namespace vkp {

namespace {

// The floor frame's axes in camera coordinates: x across, y up (the normal), z forward. Forward
// is the optical axis levelled, or, for a camera looking straight down, the image's up.
Eigen::Matrix3d floor_axes(const Eigen::Vector3d& up) {
  const auto level = [&up](const Eigen::Vector3d& a) { return (a - a.dot(up) * up).normalized(); };
  const Eigen::Vector3d optical(0, 0, 1);
  const Eigen::Vector3d forward = std::abs(optical.dot(up)) < 0.99 ? level(optical) : level(Eigen::Vector3d(0, -1, 0));
  Eigen::Matrix3d r;
  r.row(0) = forward.cross(up);
  r.row(1) = up;
  r.row(2) = forward;
  return r;
}

}  // namespace

PlanViewParams plan_view_params(const Intrinsics& camera, const FloorPlane& floor, float cell_m, float min_height_m,
                                float max_height_m, float max_depth_m) {
  require(std::isfinite(camera.fx) && std::isfinite(camera.fy) && camera.fx > 0 && camera.fy > 0 &&
              std::isfinite(camera.cx) && std::isfinite(camera.cy),
          "plan-view: the camera's focal lengths must be positive and its centre finite");
  require(camera.width >= 1 && camera.height >= 1 && camera.width <= kMaxImageSide && camera.height <= kMaxImageSide,
          "plan-view: the camera's image size must be 1.." + std::to_string(kMaxImageSide) + " per side");
  const double norm = floor.normal().norm();
  require(floor.coeffs.allFinite() && norm > 1e-9, "plan-view: the floor plane needs a finite, non-zero normal");
  require(std::isfinite(max_depth_m) && max_depth_m >= 0.1 && max_depth_m <= 100,
          "plan-view: max_depth_m must be in 0.1..100 m, got " + std::to_string(max_depth_m));
  require(std::isfinite(min_height_m) && std::isfinite(max_height_m) && min_height_m < max_height_m,
          "plan-view: the height band must be finite with min_height_m < max_height_m");

  PlanViewParams p;
  p.image = {camera.width, camera.height};
  const Eigen::Vector3d up = floor.normal() / norm;
  const Eigen::Matrix3d r = floor_axes(up);
  for (int i = 0; i < 9; ++i) p.rotation[i] = static_cast<float>(r(i / 3, i % 3));
  p.translation = {0.0f, static_cast<float>(floor.coeffs[3] / norm), 0.0f};
  p.inv_fx = static_cast<float>(1.0 / camera.fx);
  p.inv_fy = static_cast<float>(1.0 / camera.fy);
  p.cx = static_cast<float>(camera.cx);
  p.cy = static_cast<float>(camera.cy);
  p.min_height_m = min_height_m;
  p.max_height_m = max_height_m;
  p.max_depth_m = max_depth_m;
  p.weight_scale = plan_view_weight_scale(p.image, camera.fx, camera.fy, max_depth_m);
  p.area_scale = static_cast<float>(static_cast<double>(p.inv_fx) * static_cast<double>(p.inv_fy) * p.weight_scale);

  const double widest = std::max(std::abs(camera.cx), std::abs(camera.width - 1 - camera.cx)) / camera.fx;
  const double x_half = std::min(max_depth_m * widest, 50.0) + cell_m;
  p.grid.cell_m = cell_m;
  p.grid.columns = std::clamp(static_cast<int>(std::ceil(2 * x_half / cell_m)), 1, kMaxImageSide);
  p.grid.rows = std::clamp(static_cast<int>(std::ceil(max_depth_m / cell_m)), 1, kMaxImageSide);
  p.grid.x0_m = static_cast<float>(-0.5 * p.grid.columns * cell_m);
  p.grid.z0_m = 0.0f;
  p.grid.validate();
  return p;
}

}  // namespace vkp
