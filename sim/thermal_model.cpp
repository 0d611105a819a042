#include "sim/thermal_model.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/random.h"

namespace vkp::sim {

cv::Mat apparent_temperature(const Scene& scene, const GBuffer& g) {
  cv::Mat t(g.height, g.width, CV_64FC1, cv::Scalar(scene.ambient_k));
  for (int v = 0; v < g.height; ++v) {
    auto* row = t.ptr<double>(v);
    for (int u = 0; u < g.width; ++u) {
      const size_t i = g.index(u, v);
      if (g.prim[i] < 0) continue;
      const Material& m = material_at(scene, g, i);
      const double e = m.emissivity * (1.0 - std::pow(1.0 - g.cos_incidence[i], 5.0));
      row[u] = e * m.temperature_k + (1.0 - e) * scene.ambient_k;
    }
  }
  return t;
}

cv::Mat thermal_image(const Scene& scene, const GBuffer& g, const ThermalParams& p, std::mt19937_64& column_rng,
                      std::mt19937_64& noise_rng) {
  const cv::Mat t = apparent_temperature(scene, g);
  std::vector<double> column(g.width);
  for (double& c : column) c = p.column_sigma_k * gaussian(column_rng);
  cv::Mat out(g.height, g.width, CV_16UC1);
  const int w = g.width, h = g.height;
  for (int v = 0; v < h; ++v) {
    auto* row = out.ptr<uint16_t>(v);
    for (int u = 0; u < w; ++u) {
      // 3x3 binomial blur, edges clamped.
      double sum = 0;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int x = std::clamp(u + du, 0, w - 1), y = std::clamp(v + dv, 0, h - 1);
          sum += t.at<double>(y, x) * (du == 0 ? 2 : 1) * (dv == 0 ? 2 : 1);
        }
      const double kelvin = sum / 16.0 + column[u] + p.netd_k * gaussian(noise_rng);
      row[u] = static_cast<uint16_t>(std::clamp(std::round(kelvin * 100.0), 0.0, 65535.0));
    }
  }
  return out;
}

}  // namespace vkp::sim
