// A thermal camera (320x240, 16-bit radiometric output in kelvin x 100). A surface at T_s with
// emissivity ε, seen at incidence θ, appears at
//   T_app = ε_θ·T_s + (1 − ε_θ)·T_air,   ε_θ = ε·(1 − (1 − cosθ)^5)
// (emissivity drops at grazing angles, where the surface reflects the room instead). The optics
// blur with a 3x3 binomial kernel; the sensor adds a fixed offset per column (fixed-pattern noise,
// the same for the whole run) and temporal noise of NETD per pixel.
#pragma once
#include <random>

#include <opencv2/core.hpp>

#include "sim/renderer.h"
#include "sim/scene.h"

namespace vkp::sim {

struct ThermalParams {
  double netd_k = 0.05;         // noise-equivalent temperature difference (1σ)
  double column_sigma_k = 0.08; // fixed-pattern column offsets (1σ)
};

// Apparent temperature (K) of every pixel before blur and noise.
cv::Mat apparent_temperature(const Scene& scene, const GBuffer& g);  // CV_64FC1

// 16-bit kelvin x 100. column_rng draws the fixed pattern (seed it per run), noise_rng the NETD.
cv::Mat thermal_image(const Scene& scene, const GBuffer& g, const ThermalParams& p, std::mt19937_64& column_rng,
                      std::mt19937_64& noise_rng);

}  // namespace vkp::sim
