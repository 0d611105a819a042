#include "sim/materials.h"

#include <cmath>

namespace vkp::sim {

namespace {

float lattice(int x, int y, int z, uint32_t seed) {
  uint32_t h = seed * 0x9e3779b9u;
  h ^= static_cast<uint32_t>(x) * 0x85ebca6bu;
  h = (h ^ (h >> 13)) * 0xc2b2ae35u;
  h ^= static_cast<uint32_t>(y) * 0x27d4eb2fu;
  h = (h ^ (h >> 15)) * 0x165667b1u;
  h ^= static_cast<uint32_t>(z) * 0xd3a2646cu;
  h = (h ^ (h >> 16)) * 0x85ebca6bu;
  h ^= h >> 13;
  return static_cast<float>(h & 0xffffffu) / static_cast<float>(0xffffff);
}

float smooth(float t) { return t * t * (3 - 2 * t); }

// Two octaves: enough texture at both the near and the far end of the stereo range.
float fractal(const Eigen::Vector3d& p, uint32_t seed) {
  return 0.65f * value_noise(p, seed) + 0.35f * value_noise(p * 2.7, seed + 17);
}

}  // namespace

float value_noise(const Eigen::Vector3d& p, uint32_t seed) {
  const double fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
  const int x = static_cast<int>(fx), y = static_cast<int>(fy), z = static_cast<int>(fz);
  const float tx = smooth(static_cast<float>(p.x() - fx)), ty = smooth(static_cast<float>(p.y() - fy)),
              tz = smooth(static_cast<float>(p.z() - fz));
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  const float c00 = lerp(lattice(x, y, z, seed), lattice(x + 1, y, z, seed), tx);
  const float c10 = lerp(lattice(x, y + 1, z, seed), lattice(x + 1, y + 1, z, seed), tx);
  const float c01 = lerp(lattice(x, y, z + 1, seed), lattice(x + 1, y, z + 1, seed), tx);
  const float c11 = lerp(lattice(x, y + 1, z + 1, seed), lattice(x + 1, y + 1, z + 1, seed), tx);
  return lerp(lerp(c00, c10, ty), lerp(c01, c11, ty), tz);
}

Eigen::Vector3f albedo_at(const Material& m, const Eigen::Vector3d& local) {
  const Eigen::Vector3d p = local / m.scale_m;
  const float n = fractal(p, m.texture_seed) - 0.5f;
  Eigen::Vector3f base = m.albedo;
  switch (m.texture) {
    case Texture::kNoise: break;
    case Texture::kStripes:
      if (std::fmod(std::abs(p.z()) * 0.25, 1.0) < 0.5) base = m.albedo2;
      break;
    case Texture::kTiles: {
      // Tiles 8 texture units wide with a grout line of 0.4 units.
      const double gx = std::fmod(std::abs(p.x()), 8.0), gy = std::fmod(std::abs(p.y()), 8.0);
      if (gx < 0.4 || gy < 0.4) base = m.albedo2;
      break;
    }
    case Texture::kGrain: {
      const float g = value_noise({p.x() * 0.15, p.y() * 3.0, p.z() * 3.0}, m.texture_seed + 5) - 0.5f;
      return (base * (1.0f + m.contrast * (n + 1.2f * g))).cwiseMax(0.0f).cwiseMin(1.0f);
    }
  }
  return (base * (1.0f + 2.0f * m.contrast * n)).cwiseMax(0.0f).cwiseMin(1.0f);
}

}  // namespace vkp::sim
