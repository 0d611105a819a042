// Colour and grey images from a G-buffer: textured reflectance lit by one ceiling light
// (Lambert) plus ambient light, then Gaussian sensor noise. Lighting depends only on the surface
// point, not on the viewpoint, so the two views of a stereo pair agree photometrically.
#pragma once
#include <random>

#include <opencv2/core.hpp>

#include "sim/renderer.h"
#include "sim/scene.h"

namespace vkp::sim {

struct ShadingParams {
  double ambient = 0.45;  // share of light reaching every surface
  double diffuse = 0.6;   // share from the ceiling light, times cos(angle to it)
  double noise_sigma = 2.0;  // grey levels (8-bit) of Gaussian sensor noise
};

// Linear RGB 0..1 of a hit pixel (nothing hit: black).
Eigen::Vector3f radiance(const Scene& scene, const GBuffer& g, size_t i, const ShadingParams& p);

cv::Mat color_image(const Scene& scene, const GBuffer& g, const ShadingParams& p, std::mt19937_64& rng);  // 8UC3, BGR
cv::Mat grey_image(const Scene& scene, const GBuffer& g, const ShadingParams& p, std::mt19937_64& rng);   // 8UC1

}  // namespace vkp::sim
