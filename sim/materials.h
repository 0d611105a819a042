// What a surface looks like to each sensor: colour and texture (colour and stereo images), near-
// infrared reflectivity (the Kinect's and ToF camera's return), temperature and emissivity
// (thermal). Textures are procedural functions of the point in the primitive's own frame, so both
// views of a stereo pair see the same pattern on the same surface point.
#pragma once
#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace vkp::sim {

enum class Texture : unsigned char {
  kNoise,    // fractal value noise (plaster, fabric, skin)
  kStripes,  // bands along local z (striped shirts, blinds)
  kTiles,    // square tiles with grout lines in local x-y (floors)
  kGrain,    // noise stretched along local x (wood)
};

struct Material {
  std::string name;
  Eigen::Vector3f albedo{0.5f, 0.5f, 0.5f};   // RGB reflectance 0..1
  Eigen::Vector3f albedo2{0.3f, 0.3f, 0.3f};  // second colour of stripes and tiles
  Texture texture = Texture::kNoise;
  float scale_m = 0.05f;    // feature size of the texture
  float contrast = 0.25f;   // relative amplitude of the noise
  float ir_reflectivity = 0.6f;  // 0..1, at 850 nm (ToF amplitude)
  float temperature_k = 294.0f;
  float emissivity = 0.95f;
  uint32_t texture_seed = 0;
};

// Reflectance (RGB 0..1) at a point given in the primitive's frame.
Eigen::Vector3f albedo_at(const Material& m, const Eigen::Vector3d& local);

// Value noise in [0, 1] with smooth interpolation, pure function of (point, seed).
float value_noise(const Eigen::Vector3d& p, uint32_t seed);

}  // namespace vkp::sim
