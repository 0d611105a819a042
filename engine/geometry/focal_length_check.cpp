#include "engine/geometry/focal_length_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vkp {

std::string implausible_focal_length(const Intrinsics& k) {
  const double side = std::max(k.width, k.height);
  const double lo = 0.05 * side, hi = 100.0 * side;
  for (const auto& [name, f] : {std::pair{"fx", k.fx}, std::pair{"fy", k.fy}})
    if (!(std::isfinite(f) && f >= lo && f <= hi)) {
      char why[160];
      std::snprintf(why, sizeof why, "%s = %g is not a focal length for a %dx%d image (expected %g..%g px)", name, f,
                    k.width, k.height, lo, hi);
      return why;
    }
  return "";
}

}  // namespace vkp
