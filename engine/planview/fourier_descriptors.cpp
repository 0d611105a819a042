#include "engine/planview/fourier_descriptors.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "engine/core/error.h"

namespace vkp::planview {

std::vector<Eigen::Vector2d> sample_equal_arc(const std::vector<Eigen::Vector2d>& polygon, int n) {
  require(n >= 1, "sample_equal_arc: n must be at least 1, got " + std::to_string(n));
  const size_t m = polygon.size();
  std::vector<double> edge(m);
  double perimeter = 0;
  for (size_t i = 0; i < m; ++i) {
    edge[i] = (polygon[(i + 1) % m] - polygon[i]).norm();
    perimeter += edge[i];
  }
  require(m >= 2 && perimeter > 0, "sample_equal_arc: the contour needs two distinct points");
  const double step = perimeter / n;
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<size_t>(n));
  size_t i = 0;
  double walked = 0;  // arc length at the start of edge i
  for (int k = 0; k < n; ++k) {
    const double at = k * step;
    while (i + 1 < m && walked + edge[i] <= at) walked += edge[i++];
    const double t = edge[i] > 0 ? std::min(1.0, (at - walked) / edge[i]) : 0.0;
    out.push_back(polygon[i] + t * (polygon[(i + 1) % m] - polygon[i]));
  }
  return out;
}

std::vector<double> centroid_distances(const std::vector<Eigen::Vector2d>& samples) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& s : samples) c += s;
  if (!samples.empty()) c /= static_cast<double>(samples.size());
  std::vector<double> r;
  r.reserve(samples.size());
  for (const auto& s : samples) r.push_back((s - c).norm());
  return r;
}

std::vector<double> fourier_magnitudes(const std::vector<double>& r) {
  const size_t n = r.size();
  const auto fd = [&](size_t k) {
    std::complex<double> sum = 0;
    for (size_t t = 0; t < n; ++t)
      sum += r[t] * std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>((t * k) % n) / static_cast<double>(n));
    return sum / static_cast<double>(n);
  };
  const double dc = std::abs(fd(0));
  std::vector<double> f(n / 2, 0.0);
  if (dc == 0) return f;
  for (size_t k = 1; k <= n / 2; ++k) f[k - 1] = std::abs(fd(k)) / dc;
  return f;
}

std::vector<double> fourier_descriptors(const std::vector<Eigen::Vector2d>& polygon, int n) {
  return fourier_magnitudes(centroid_distances(sample_equal_arc(polygon, n)));
}

}  // namespace vkp::planview
