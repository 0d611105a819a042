#include "engine/floor/depth_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "engine/core/error.h"

namespace vkp {

namespace {

constexpr int kNormalReach = 2;  // cells to the neighbours a normal is taken from
// Sensor noise bends the two halves of a far floor's chord by 20-30 deg (4 cm of noise over
// 15 cm at 5 m); a floor meeting a wall or a leg bends them by 60-90.
constexpr float kCreaseDeg = 45;

int sample_at(const DepthSamples& s, int gx, int gy) {
  if (gx < 0 || gy < 0 || gx >= s.grid_width || gy >= s.grid_height) return -1;
  return s.cell_sample[static_cast<std::size_t>(gy) * s.grid_width + gx];
}

Eigen::Vector3f point(const DepthSamples& s, int i) { return {s.x[i], s.y[i], s.z[i]}; }

// The tangent through sample i along grid direction (dx, dy): between its neighbours on either
// side, or from i to the one neighbour present; nullopt when neither is. Where the two halves
// bend by more than kCreaseDeg, i sits on a crease (floor meeting a wall, the floor seen between
// two legs): the shorter half is kept, since a depth jump makes the half across it long, and the
// chord over the crease would pass for a floor-like normal.
std::optional<Eigen::Vector3f> tangent(const DepthSamples& s, int i, int dx, int dy) {
  const int gx = s.cell_x(i), gy = s.cell_y(i);
  const int a = sample_at(s, gx - kNormalReach * dx, gy - kNormalReach * dy);
  const int b = sample_at(s, gx + kNormalReach * dx, gy + kNormalReach * dy);
  if (a < 0 && b < 0) return std::nullopt;
  if (a < 0 || b < 0) return point(s, b < 0 ? i : b) - point(s, a < 0 ? i : a);
  const Eigen::Vector3f in = point(s, i) - point(s, a), out = point(s, b) - point(s, i);
  if (in.dot(out) >= std::cos(kCreaseDeg * static_cast<float>(M_PI) / 180) * in.norm() * out.norm()) return in + out;
  return in.squaredNorm() < out.squaredNorm() ? in : out;
}

void add_normals(DepthSamples& s) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  s.nx.assign(s.size(), nan);
  s.ny.assign(s.size(), nan);
  s.nz.assign(s.size(), nan);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int k = static_cast<int>(i);
    const auto across = tangent(s, k, 1, 0), down = tangent(s, k, 0, 1);
    if (!across || !down) continue;
    Eigen::Vector3f n = across->cross(*down);
    if (!(n.squaredNorm() > 0)) continue;
    n.normalize();
    if (n.dot(point(s, k)) > 0) n = -n;  // a visible surface faces the camera
    s.nx[i] = n.x();
    s.ny[i] = n.y();
    s.nz[i] = n.z();
  }
}

}  // namespace

int grid_step_for(int width, int height, int target_samples) {
  const double pixels = static_cast<double>(width) * height;
  return std::max(1, static_cast<int>(std::lround(std::sqrt(pixels / std::max(1, target_samples)))));
}

DepthSamples sample_depth_grid(const DepthFrame& frame, const PinholeCamera& camera, int step) {
  require(step >= 1, "sample_depth_grid: step must be >= 1, got " + std::to_string(step));
  require(static_cast<std::size_t>(frame.width) * frame.height == frame.depth_m.size(),
          frame.source + ": depth has " + std::to_string(frame.depth_m.size()) + " values for " +
              std::to_string(frame.width) + "x" + std::to_string(frame.height));
  DepthSamples s;
  s.step = step;
  s.grid_width = frame.width / step;
  s.grid_height = frame.height / step;
  s.cell_sample.assign(static_cast<std::size_t>(s.grid_width) * s.grid_height, -1);
  const int offset = step / 2;  // the cell's centre pixel
  for (int gy = 0; gy < s.grid_height; ++gy)
    for (int gx = 0; gx < s.grid_width; ++gx) {
      const int u = gx * step + offset, v = gy * step + offset;
      const float d = frame.at(u, v);
      if (!(std::isfinite(d) && d > 0)) continue;
      const Eigen::Vector3d p = camera.back_project(u, v, d);
      const int cell = gy * s.grid_width + gx;
      s.cell_sample[cell] = static_cast<int32_t>(s.z.size());
      s.sample_cell.push_back(cell);
      s.x.push_back(static_cast<float>(p.x()));
      s.y.push_back(static_cast<float>(p.y()));
      s.z.push_back(static_cast<float>(p.z()));
    }
  add_normals(s);
  return s;
}

}  // namespace vkp
