#include "engine/stereo/yd_mounds.h"

#include <algorithm>
#include <cmath>

namespace vkp {

namespace {

// Whether cell (b, y) is the largest of the window [b0, b1] x [y0, y1]; ties go to the cell that
// comes first in raster order, so a flat top gives one mound.
bool is_window_max(const YdPlane& p, int b, int y, int b0, int b1, int y0, int y1) {
  const float v = p.at(b, y);
  for (int bb = b0; bb <= b1; ++bb)
    for (int yy = y0; yy <= y1; ++yy) {
      const float w = p.at(bb, yy);
      const bool earlier = bb < b || (bb == b && yy < y);
      if (w > v || (earlier && w == v)) return false;
    }
  return true;
}

// The largest value of bins [b0, b1] at column y; -1 outside the image (no valley there).
float column_max(const YdPlane& p, int y, int b0, int b1) {
  if (y < 0 || y >= p.shape.columns) return -1.0f;
  float m = 0;
  for (int b = b0; b <= b1; ++b) m = std::max(m, p.at(b, y));
  return m;
}

bool has_valley(const YdPlane& p, int b, int y, int b0, int b1, int width, float limit) {
  for (int side : {-1, 1}) {
    const float v = column_max(p, y + side * width, b0, b1);
    if (v >= 0 && v < limit) return true;
  }
  return false;
}

}  // namespace

double expected_person_mass(const YdParams& params, const YdPlaneShape& shape, int bin, double person_height_m) {
  const double d = shape.disparity_of_bin(bin);
  const double wb = params.body_width_px(d);
  const int half = static_cast<int>(std::floor(wb / 4));
  const double sigma = wb / (8 * std::sqrt(-std::log(0.5)));
  double weights = 1;
  for (int u = 1; u <= half; ++u) weights += 2 * std::exp(-(u / sigma) * (u / sigma));
  return person_height_m * d / params.baseline_m * weights;
}

std::vector<YdMound> find_yd_mounds(const YdPlane& plane, const YdParams& params, const YdMoundOptions& options) {
  const YdPlaneShape& s = plane.shape;
  std::vector<YdMound> mounds;
  for (int b = 1; b < s.bins; ++b) {
    const double d = s.disparity_of_bin(b);
    const DisparityRange r = params.thickness_range(d);
    const int down = std::max(1, static_cast<int>(std::floor((d - r.lo) * s.bins_per_pixel)));
    const int up = std::max(1, static_cast<int>(std::min<double>(s.bins, std::floor((r.hi - d) * s.bins_per_pixel))));
    const int reach = std::max(1, static_cast<int>(std::lround(params.body_width_px(d) / 2)));
    const double expected = expected_person_mass(params, s, b, options.person_height_m);
    for (int y = 0; y < s.columns; ++y) {
      const float v = plane.at(b, y);
      if (!(v > 0) || v < options.min_strength * expected) continue;
      // The 3x3 test first: it rejects almost every cell cheaply.
      if (!is_window_max(plane, b, y, std::max(1, b - 1), std::min(s.bins - 1, b + 1), std::max(0, y - 1),
                         std::min(s.columns - 1, y + 1)))
        continue;
      const int b0 = std::max(1, b - down), b1 = std::min(s.bins - 1, b + up);
      if (!is_window_max(plane, b, y, b0, b1, std::max(0, y - reach), std::min(s.columns - 1, y + reach))) continue;
      if (!has_valley(plane, b, y, b0, b1, 2 * reach, static_cast<float>(options.valley_fraction) * v)) continue;
      mounds.push_back({y, b, d, v, v / expected});
    }
  }
  std::sort(mounds.begin(), mounds.end(), [](const YdMound& a, const YdMound& b) { return a.strength > b.strength; });
  return mounds;
}

}  // namespace vkp
