// Argument checks of the plan-view density kernel (seed 004), shared by both backends.
#include <cmath>
#include <string>

#include "engine/core/error.h"
#include "engine/kernels/backend.h"
#include "engine/kernels/backend_checks.h"

namespace vkp {

using checks::check_image_shape;
using checks::require_bytes;

namespace {

bool all_finite(const float* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

void check_params(const PlanViewParams& p) {
  check_image_shape(p.image, "plan_view_density");
  try {
    p.grid.validate();
  } catch (const Error& e) {
    throw Error(std::string("plan_view_density: ") + e.what());
  }
  require(all_finite(p.rotation.data(), 9) && all_finite(p.translation.data(), 3),
          "plan_view_density: the camera-to-floor rotation and translation must be finite");
  require(std::isfinite(p.inv_fx) && std::isfinite(p.inv_fy) && p.inv_fx > 0 && p.inv_fy > 0 && std::isfinite(p.cx) &&
              std::isfinite(p.cy),
          "plan_view_density: inv_fx and inv_fy must be positive and the centre finite");
  require(std::isfinite(p.min_height_m) && std::isfinite(p.max_height_m) && p.min_height_m < p.max_height_m,
          "plan_view_density: the height band must be finite with min_height_m < max_height_m");
  require(std::isfinite(p.max_depth_m) && p.max_depth_m > 0, "plan_view_density: max_depth_m must be positive");
  // Every reading at max_depth_m in one cell: the sum must stay inside 32 bits.
  const double worst = (static_cast<double>(p.max_depth_m) * p.max_depth_m * p.area_scale + 0.5) *
                       static_cast<double>(p.image.pixels());
  require(std::isfinite(p.area_scale) && p.area_scale > 0 && worst < 4294967296.0,
          "plan_view_density: area_scale must be positive and small enough that no cell's sum wraps 32 bits "
          "(plan_view_weight_scale)");
}

}  // namespace

void Backend::plan_view_density(const Buffer& depth, const PlanViewParams& params, Buffer& density) {
  require_frame("plan_view_density");
  check_params(params);
  require_bytes(depth, params.image.pixels() * sizeof(float), "plan_view_density depth");
  require_bytes(density, params.grid.bytes(), "plan_view_density density");
  require(&depth != &density, "plan_view_density: depth and density must be different buffers");
  run_plan_view_density(depth, params, density);
}

}  // namespace vkp
