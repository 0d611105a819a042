// A time-of-flight camera (SwissRanger SR4000-like: 176x144, 30 MHz modulation). It measures the
// radial range r of each pixel from the phase of the returned light, whose amplitude is
//   A = ρ·cosθ / r²            (ρ: near-IR reflectivity, θ: incidence angle, r in m)
// and whose range noise falls with the return (shot noise):
//   σ_r = σ_ref · sqrt(A_ref / A),  A_ref = 1 (ρ = 1, θ = 0, r = 1 m)
// Pixels with A < A_min, or beyond the non-ambiguity range c/(2·f_mod) = 5 m, have no reading.
// At depth edges a pixel sees both surfaces and reports a range in between ("flying pixels").
#pragma once
#include <random>
#include <vector>

#include "sim/renderer.h"
#include "sim/scene.h"

namespace vkp::sim {

struct TofParams {
  double sigma_ref_m = 0.002;   // σ_r at A_ref: 4 mm at 2 m on a white wall, as the SR4000's data sheet
  double amplitude_min = 0.005; // below: no reading (dark, far or grazing surfaces)
  double max_range_m = 5.0;     // non-ambiguity range at 30 MHz
  double min_range_m = 0.3;
  double edge_jump_m = 0.15;    // neighbours differing by more than this make a mixed pixel
  double mixed_pixel_probability = 0.5;
  double amplitude_scale = 20000; // amplitude image value per unit A (16-bit)
};

double tof_range_sigma(double amplitude, const TofParams& p);

struct TofFrame {
  std::vector<float> depth_m;       // z (m), 0 = no reading
  std::vector<uint16_t> amplitude;  // A·amplitude_scale, saturated at 65535
};
TofFrame tof_measure(const Scene& scene, const GBuffer& g, const View& view, const TofParams& p, std::mt19937_64& rng);

}  // namespace vkp::sim
