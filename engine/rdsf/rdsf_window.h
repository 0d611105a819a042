// The window the rdsf_score kernel scores (engine/kernels/rdsf_kernels.h), made from an image box:
// its cells' pixel edges and the bins in front of it.
#pragma once
#include <cstdint>

#include <vkpeople/geometry.hpp>

#include "engine/kernels/rdsf_kernels.h"
#include "engine/rdsf/rdsf_model.h"
#include "engine/rdsf/rdsf_rectangles.h"

namespace vkp::rdsf {

// The part of `box` the model classifies (its top window_top_fraction), cut into cells.
WindowCells window_cells(const ImageBox& box, float depth_m, const Model& model);

}  // namespace vkp::rdsf
