#include "sim/tof_model.h"

#include <algorithm>
#include <cmath>

#include "sim/random.h"

namespace vkp::sim {

double tof_range_sigma(double amplitude, const TofParams& p) { return p.sigma_ref_m * std::sqrt(1.0 / amplitude); }

namespace {

// The neighbour across the largest depth step, if it exceeds the edge threshold.
float far_neighbour(const GBuffer& g, int u, int v, double jump) {
  const float z = g.depth[g.index(u, v)];
  float best = 0, best_diff = static_cast<float>(jump);
  const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int x = u + du[k], y = v + dv[k];
    if (x < 0 || y < 0 || x >= g.width || y >= g.height) continue;
    const float n = g.depth[g.index(x, y)];
    if (n > 0 && std::abs(n - z) > best_diff) best = n, best_diff = std::abs(n - z);
  }
  return best;
}

}  // namespace

TofFrame tof_measure(const Scene& scene, const GBuffer& g, const View& view, const TofParams& p, std::mt19937_64& rng) {
  TofFrame out;
  out.depth_m.assign(g.depth.size(), 0.0f);
  out.amplitude.assign(g.depth.size(), 0);
  const Eigen::Vector3d origin = view.position();
  for (int v = 0; v < g.height; ++v)
    for (int u = 0; u < g.width; ++u) {
      const size_t i = g.index(u, v);
      const double noise = gaussian(rng), mix_draw = uniform01(rng), mix_w = uniform(rng, 0.2, 0.8);
      if (!(g.depth[i] > 0)) continue;
      const double r = (g.point[i].cast<double>() - origin).norm();
      const double rho = scene.materials[scene.prims[g.prim[i]].material].ir_reflectivity;
      const double a = rho * g.cos_incidence[i] / (r * r);
      out.amplitude[i] = static_cast<uint16_t>(std::min(65535.0, std::round(a * p.amplitude_scale)));
      if (a < p.amplitude_min || r > p.max_range_m || r < p.min_range_m) continue;
      double z = g.depth[i];
      if (mix_draw < p.mixed_pixel_probability) {
        const float other = far_neighbour(g, u, v, p.edge_jump_m);
        if (other > 0) z = mix_w * z + (1 - mix_w) * other;
      }
      // Noise is on the range; depth scales with it along the pixel's ray.
      const double range_per_depth = r / g.depth[i];
      const double r_noisy = range_per_depth * z + tof_range_sigma(a, p) * noise;
      if (r_noisy <= 0) continue;
      out.depth_m[i] = static_cast<float>(r_noisy / range_per_depth);
    }
  return out;
}

}  // namespace vkp::sim
