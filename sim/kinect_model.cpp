#include "sim/kinect_model.h"

#include <cmath>

#include "sim/materials.h"
#include "sim/random.h"

namespace vkp::sim {

double kinect_depth_sigma(double z, double f, const KinectParams& p) {
  const double q = p.disparity_step_px;
  return z * z / (f * p.baseline_m) * std::sqrt(p.disparity_sigma_px * p.disparity_sigma_px + q * q / 12.0);
}

std::vector<uint8_t> projector_shadow(const GBuffer& g, double f, double baseline_m) {
  std::vector<uint8_t> shadow(g.depth.size(), 0);
  for (int v = 0; v < g.height; ++v) {
    double min_right = 1e30;
    for (int u = g.width - 1; u >= 0; --u) {
      const size_t i = g.index(u, v);
      if (!(g.depth[i] > 0)) continue;
      const double up = u - f * baseline_m / g.depth[i];
      // Half a pixel of slack: neighbours on one continuous surface never shadow each other.
      if (up > min_right + 0.5) shadow[i] = 1;
      min_right = std::min(min_right, up);
    }
  }
  return shadow;
}

namespace {

// The nearer 4-neighbour across a relative depth step, or 0 when the pixel is not beside an edge
// (a step to a farther neighbour only: then returns -1).
float edge_neighbour(const GBuffer& g, int u, int v, double jump) {
  const float z = g.depth[g.index(u, v)];
  float nearer = 0;
  bool edge = false;
  const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int x = u + du[k], y = v + dv[k];
    if (x < 0 || y < 0 || x >= g.width || y >= g.height) continue;
    const float n = g.depth[g.index(x, y)];
    if (!(n > 0) || std::abs(n - z) <= jump * z) continue;
    edge = true;
    if (n < z && (nearer == 0 || n < nearer)) nearer = n;
  }
  return edge ? (nearer > 0 ? nearer : -1.0f) : 0.0f;
}

bool in_margin(const ImageMargin& m, int u, int v, int width, int height) {
  return u < m.left || v < m.top || u >= width - m.right || v >= height - m.bottom;
}

}  // namespace

std::vector<float> kinect_depth(const Scene& scene, const GBuffer& g, double f, const KinectParams& p,
                                std::mt19937_64& rng) {
  const std::vector<uint8_t> shadow = projector_shadow(g, f, p.baseline_m);
  const uint32_t blotch_seed = static_cast<uint32_t>(rng());
  std::vector<float> out(g.depth.size(), 0.0f);
  const double fb = f * p.baseline_m;
  for (int v = 0; v < g.height; ++v)
    for (int u = 0; u < g.width; ++u) {
      const size_t i = g.index(u, v);
      double z = g.depth[i];
      // Every pixel draws the same numbers whether or not it reads, so one pixel's fate does not
      // shift the noise of the rest.
      const double noise = gaussian(rng), drop = uniform01(rng);
      if (!(z > 0) || shadow[i] || g.cos_incidence[i] < p.min_cos_incidence) continue;
      if (in_margin(p.margin, u, v, g.width, g.height)) continue;
      const double rho = material_at(scene, g, i).ir_reflectivity;
      const double blotch = 0.5 + value_noise({u / p.dropout_blotch_px, v / p.dropout_blotch_px, 0.5}, blotch_seed);
      if (rho * g.cos_incidence[i] / (z * z) < p.return_min * blotch) continue;
      const float other = edge_neighbour(g, u, v, p.edge_jump);
      if (other != 0) {
        if (drop < p.edge_dropout) continue;
        if (other > 0 && drop < p.edge_dropout + p.edge_bleed) z = other;
      }
      const double d = fb / z + p.disparity_sigma_px * noise;
      const double dq = std::round(d / p.disparity_step_px) * p.disparity_step_px;
      if (dq <= 0) continue;
      const double zq = fb / dq;
      if (zq < p.min_range_m || zq > p.max_range_m) continue;
      out[i] = static_cast<float>(zq);
    }
  return out;
}

}  // namespace vkp::sim
