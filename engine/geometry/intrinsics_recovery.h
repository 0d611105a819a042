// Recovers the pinhole intrinsics implied by an organized cloud: pixel (u, v) holds the point
// whose projection is u = fx*x/z + cx, v = fy*y/z + cy, so two 1-D least-squares fits give them.
#pragma once
#include <cstddef>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

namespace vkp {

struct RecoveredIntrinsics {
  Intrinsics camera;
  double rms_px = 0;       // root-mean-square reprojection residual over the points used
  std::size_t points = 0;  // valid points used in the fit
};

// Throws Error naming cloud.source when fewer than 3 valid points or the fit is degenerate.
RecoveredIntrinsics recover_intrinsics(const OrganizedCloud& cloud);

}  // namespace vkp
