#include "host/tracking/hue_histogram.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace vkp::tracking {

namespace {

// Hue in [0, 1) and saturation, value in [0, 1] of an RGB pixel (the hexcone model).
void to_hsv(uint8_t r8, uint8_t g8, uint8_t b8, double& h, double& s, double& v) {
  const double r = r8 / 255.0, g = g8 / 255.0, b = b8 / 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  v = mx;
  s = mx > 0 ? c / mx : 0;
  if (c <= 0) {
    h = 0;
    return;
  }
  double sector = mx == r ? std::fmod((g - b) / c, 6.0) : mx == g ? (b - r) / c + 2 : (r - g) / c + 4;
  if (sector < 0) sector += 6;
  h = sector / 6;
}

}  // namespace

std::vector<float> hue_histogram(const DepthFrame& f, const ImageBox& box, double depth_m, const HueOptions& o) {
  if (!f.has_rgb()) return {};
  require(o.bins > 0, "HueOptions::bins: must be positive");
  const int x0 = std::clamp(static_cast<int>(box.u), 0, f.width), x1 = std::clamp(static_cast<int>(box.u + box.w), 0, f.width);
  const int y0 = std::clamp(static_cast<int>(box.v), 0, f.height), y1 = std::clamp(static_cast<int>(box.v + box.h), 0, f.height);
  std::vector<float> hist(static_cast<size_t>(o.bins), 0.0f);
  int counted = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const float z = f.at(x, y);
      if (!(z > 0) || !std::isfinite(z) || std::abs(z - depth_m) > o.depth_band_m) continue;
      const uint8_t* p = &f.rgb[3 * (static_cast<size_t>(y) * f.width + x)];
      double h, s, v;
      to_hsv(p[0], p[1], p[2], h, s, v);
      if (s < o.min_saturation || v < o.min_value) continue;
      hist[std::min(o.bins - 1, static_cast<int>(h * o.bins))] += 1;
      ++counted;
    }
  if (counted < o.min_pixels) return {};
  for (float& b : hist) b /= static_cast<float>(counted);
  return hist;
}

void follow_hue(std::vector<float>& track, const std::vector<float>& seen, double memory) {
  if (seen.empty()) return;
  if (track.size() != seen.size()) {
    track = seen;
    return;
  }
  for (size_t b = 0; b < track.size(); ++b) track[b] = static_cast<float>(memory * track[b] + (1 - memory) * seen[b]);
}

double hue_difference(const std::vector<float>& a, const std::vector<float>& b) {
  require(a.size() == b.size(), "hue_difference: histograms of different sizes");
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d += std::abs(a[i] - b[i]);
  return d;
}

}  // namespace vkp::tracking
