#include "engine/rdsf/rdsf_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vkp::rdsf {

namespace {
int32_t edge(double start, double length, int k, int cells) {
  const double v = std::round(start + length * k / cells);
  return static_cast<int32_t>(std::clamp(v, -1e6, 1e6));  // far outside any image, still int
}
}  // namespace

WindowCells window_cells(const ImageBox& box, float depth_m, const Model& m) {
  WindowCells w{};
  const double h = box.h * m.window_top_fraction;
  for (int k = 0; k <= kCellsX; ++k) w.col[k] = edge(box.u, box.w, k, kCellsX);
  for (int k = 0; k <= kCellsY; ++k) w.row[k] = edge(box.v, h, k, kCellsY);
  const std::vector<float> edges = m.binning.edges();
  const float limit = depth_m - m.occlusion_margin_m;
  // A bin is occluding only when all of it is in front: its upper edge is at or before the limit.
  uint32_t n = 0;
  while (n < static_cast<uint32_t>(m.binning.bins) && edges[n + 1] <= limit) ++n;
  w.occluding_bins = n;
  uint32_t first = 0, end = static_cast<uint32_t>(m.binning.bins);
  if (m.relative_bins > 0) {
    const int own = std::clamp(static_cast<int>(std::floor((depth_m - m.binning.min_m) / m.binning.bin_m)), 0,
                               m.binning.bins - 1);
    first = static_cast<uint32_t>(std::max(0, own - m.relative_bins));
    end = static_cast<uint32_t>(std::min(m.binning.bins, own + 1 + m.relative_bins));
  }
  w.bin_range = first | end << 16;
  return w;
}

}  // namespace vkp::rdsf
