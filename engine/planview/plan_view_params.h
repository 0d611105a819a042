// The plan-view density kernel's parameters for a camera and its floor (engine/kernels/
// plan_view_layout.h has the frame and the grid they describe).
#pragma once
#include <vkpeople/geometry.hpp>

#include "engine/kernels/plan_view_layout.h"

namespace vkp {

// The parameters for a camera and its floor: the rotation and translation from `floor`, the
// grid covering x in [-x_half, x_half] and z in [0, max_depth_m] with x_half the half width the
// camera sees at max_depth_m. Throws Error (naming the field) on an invalid camera or floor.
PlanViewParams plan_view_params(const Intrinsics& camera, const FloorPlane& floor, float cell_m, float min_height_m,
                                float max_height_m, float max_depth_m);

}  // namespace vkp
