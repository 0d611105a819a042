#include "sim/tof_model.h"

#include <algorithm>
#include <cmath>

#include "sim/random.h"

namespace vkp::sim {

double tof_range_sigma(double amplitude, const TofParams& p) { return p.sigma_ref_m * std::sqrt(1.0 / amplitude); }

namespace {

constexpr double kLightSpeed = 299792458.0;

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

double reflectivity(const Scene& scene, const GBuffer& g, size_t i) { return material_at(scene, g, i).ir_reflectivity; }

// One block's emitter: its centre pixel's surface, carrying the block's solid angle.
struct Emitter {
  Eigen::Vector3d point, normal;
  double range = 0, weight = 0;  // weight = ρ_j·Ω_j/π
  double min_d2 = 0;             // the emitter's area: closer than this, 1/d² would diverge
};

std::vector<Emitter> emitters(const Scene& scene, const GBuffer& g, const View& view, int block) {
  std::vector<Emitter> out;
  const Eigen::Vector3d origin = view.position();
  for (int v = block / 2; v < g.height; v += block)
    for (int u = block / 2; u < g.width; u += block) {
      const size_t i = g.index(u, v);
      if (!(g.depth[i] > 0) || g.cos_incidence[i] <= 0) continue;
      Emitter e;
      e.point = g.point[i].cast<double>();
      e.normal = g.normal[i].cast<double>();
      e.range = (e.point - origin).norm();
      // A pixel's solid angle is cos³γ/(fx·fy), γ its angle off the optical axis (cos γ = z/r).
      const double cos_axis = g.depth[i] / e.range;
      const double omega = block * block * cos_axis * cos_axis * cos_axis / (view.k.fx * view.k.fy);
      e.weight = reflectivity(scene, g, i) * omega / M_PI;
      e.min_d2 = e.range * e.range * omega / g.cos_incidence[i];
      out.push_back(e);
    }
  return out;
}

}  // namespace

Multipath tof_multipath(const Scene& scene, const GBuffer& g, const View& view, const TofParams& p) {
  Multipath m;
  m.re.assign(g.depth.size(), 0.0);
  m.im.assign(g.depth.size(), 0.0);
  if (p.multipath_block <= 0) return m;
  const std::vector<Emitter> source = emitters(scene, g, view, p.multipath_block);
  const Eigen::Vector3d origin = view.position();
  const double k = 2 * M_PI * p.modulation_hz / kLightSpeed;  // phase per metre of path
  for (size_t i = 0; i < g.depth.size(); ++i) {
    if (!(g.depth[i] > 0)) continue;
    const Eigen::Vector3d x = g.point[i].cast<double>(), n = g.normal[i].cast<double>();
    const double r = (x - origin).norm(), rho = reflectivity(scene, g, i);
    double re = 0, im = 0;
    for (const Emitter& e : source) {
      const Eigen::Vector3d d = e.point - x;
      const double towards = n.dot(d), away = -e.normal.dot(d);  // |d|·cosβ_i, |d|·cosα_j
      if (towards <= 0 || away <= 0) continue;  // the two surfaces do not face each other
      const double dd = d.squaredNorm(), len = std::sqrt(dd);
      const double a = rho * e.weight * towards * away / (dd * std::max(dd, e.min_d2));
      const double phase = k * (e.range + len - r);  // relative to the direct path 2r
      re += a * std::cos(phase);
      im += a * std::sin(phase);
    }
    m.re[i] = re;
    m.im[i] = im;
  }
  return m;
}

TofFrame tof_measure(const Scene& scene, const GBuffer& g, const View& view, const TofParams& p, std::mt19937_64& rng) {
  TofFrame out;
  out.depth_m.assign(g.depth.size(), 0.0f);
  out.amplitude.assign(g.depth.size(), 0);
  const Multipath bounce = tof_multipath(scene, g, view, p);
  const Eigen::Vector3d origin = view.position();
  const double metres_per_radian = kLightSpeed / (4 * M_PI * p.modulation_hz);
  for (int v = 0; v < g.height; ++v)
    for (int u = 0; u < g.width; ++u) {
      const size_t i = g.index(u, v);
      // Every pixel draws the same numbers whether or not it reads.
      const double noise = gaussian(rng), mix_draw = uniform01(rng), mix_w = uniform(rng, 0.2, 0.8);
      if (!(g.depth[i] > 0)) continue;
      const double r = (g.point[i].cast<double>() - origin).norm();
      const double direct = reflectivity(scene, g, i) * g.cos_incidence[i] / (r * r);
      // The phasor sum of the direct and the second-bounce light: its amplitude is the return,
      // its phase the range.
      const double re = direct + bounce.re[i], im = bounce.im[i];
      const double a = std::hypot(re, im);
      out.amplitude[i] = static_cast<uint16_t>(std::min(65535.0, std::round(a * p.amplitude_scale)));
      if (a < p.amplitude_min || r > p.max_range_m || r < p.min_range_m) continue;
      const double range_per_depth = r / g.depth[i];
      double z = g.depth[i] + metres_per_radian * std::atan2(im, re) / range_per_depth;
      if (mix_draw < p.mixed_pixel_probability) {
        const float other = far_neighbour(g, u, v, p.edge_jump_m);
        if (other > 0) z = mix_w * z + (1 - mix_w) * other;
      }
      // Noise is on the range; depth scales with it along the pixel's ray.
      const double r_noisy = range_per_depth * z + tof_range_sigma(a, p) * noise;
      if (r_noisy < p.min_range_m || r_noisy > p.max_range_m) continue;
      out.depth_m[i] = static_cast<float>(r_noisy / range_per_depth);
    }
  return out;
}

}  // namespace vkp::sim
