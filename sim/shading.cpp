#include "sim/shading.h"

#include <algorithm>
#include <cmath>

#include "sim/random.h"

namespace vkp::sim {

namespace {
uint8_t to_byte(double v) { return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }
}  // namespace

Eigen::Vector3f radiance(const Scene& scene, const GBuffer& g, size_t i, const ShadingParams& p) {
  const int prim = g.prim[i];
  if (prim < 0) return Eigen::Vector3f::Zero();
  const Primitive& pr = scene.prims[prim];
  const Eigen::Vector3d point = g.point[i].cast<double>();
  const Eigen::Vector3f albedo = albedo_at(scene.materials[pr.material], local_point(pr, point));
  const Eigen::Vector3d to_light = (scene.light - point).normalized();
  const double lambert = std::max(0.0, g.normal[i].cast<double>().dot(to_light));
  return albedo * static_cast<float>(p.ambient + p.diffuse * lambert);
}

cv::Mat color_image(const Scene& scene, const GBuffer& g, const ShadingParams& p, std::mt19937_64& rng) {
  cv::Mat img(g.height, g.width, CV_8UC3);
  for (int v = 0; v < g.height; ++v) {
    auto* row = img.ptr<uint8_t>(v);
    for (int u = 0; u < g.width; ++u) {
      const Eigen::Vector3f c = radiance(scene, g, g.index(u, v), p) * 255.0f;
      for (int ch = 0; ch < 3; ++ch) row[3 * u + (2 - ch)] = to_byte(c[ch] + p.noise_sigma * gaussian(rng));
    }
  }
  return img;
}

cv::Mat grey_image(const Scene& scene, const GBuffer& g, const ShadingParams& p, std::mt19937_64& rng) {
  cv::Mat img(g.height, g.width, CV_8UC1);
  for (int v = 0; v < g.height; ++v) {
    auto* row = img.ptr<uint8_t>(v);
    for (int u = 0; u < g.width; ++u) {
      const Eigen::Vector3f c = radiance(scene, g, g.index(u, v), p);
      const double y = 255.0 * (0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]);
      row[u] = to_byte(y + p.noise_sigma * gaussian(rng));
    }
  }
  return img;
}

}  // namespace vkp::sim
