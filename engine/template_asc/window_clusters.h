// Seed 000's unification of overlapping positive windows (METHODS.md A.6): mean-shift over the
// windows' centres and heights, each window pulled to the mean of the windows that overlap it
// enough, so that one person's many windows end as one mode.
#pragma once
#include <vector>

#include "engine/kernels/template_layout.h"

namespace vkp::tmpl {

struct WindowCluster {
  std::vector<int> members;  // indices into the windows given
  TemplateWindow box;        // the members' mean edges (inside the image when they all are)
};

// Mean-shift with a flat kernel: a window is in the neighbourhood of the point (cx, cy, h) when
// its centre lies within a quarter of h horizontally and an eighth of h vertically of it and its
// height within a quarter of h. Ascents that end within half a neighbourhood of each other join.
std::vector<WindowCluster> cluster_windows(const std::vector<TemplateWindow>& windows);

}  // namespace vkp::tmpl
