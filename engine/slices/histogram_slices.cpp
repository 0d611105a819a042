#include "engine/slices/histogram_slices.h"

#include <algorithm>

#include "engine/core/error.h"

namespace vkp::slices {

namespace {

double at(const std::vector<double>& h, int b) { return b >= 1 && b < static_cast<int>(h.size()) ? h[static_cast<size_t>(b)] : 0.0; }

}  // namespace

std::vector<double> fill_empty_bins(std::span<const uint32_t> histogram) {
  require(histogram.size() == static_cast<size_t>(kSliceBins), "fill_empty_bins: the histogram must have 256 bins");
  std::vector<double> raw(histogram.begin(), histogram.end());
  raw[0] = 0;
  std::vector<double> h = raw;
  for (int b = 1; b < kSliceBins; ++b)
    if (raw[static_cast<size_t>(b)] == 0) h[static_cast<size_t>(b)] = (at(raw, b - 1) + at(raw, b + 1)) / 2;
  return h;
}

std::vector<int> local_maxima(const std::vector<double>& h) {
  std::vector<int> out;
  for (int b = 1; b < static_cast<int>(h.size()); ++b)
    if (at(h, b - 1) < h[static_cast<size_t>(b)] && h[static_cast<size_t>(b)] > at(h, b + 1)) out.push_back(b);
  return out;
}

std::vector<int> second_order_maxima(const std::vector<double>& h, const std::vector<int>& maxima, double omega) {
  std::vector<int> out;
  const size_t n = maxima.size();
  for (size_t i = 0; i < n; ++i) {
    const double here = h.at(static_cast<size_t>(maxima[i]));
    const double before = i > 0 ? h.at(static_cast<size_t>(maxima[i - 1])) : 0.0;
    const double after = i + 1 < n ? h.at(static_cast<size_t>(maxima[i + 1])) : 0.0;
    if (before < here && here > after && (here - before > omega || here - after > omega)) out.push_back(maxima[i]);
  }
  return out;
}

std::vector<int> steep_maxima(const std::vector<double>& h, const std::vector<int>& maxima, double omega) {
  std::vector<int> out;
  for (int b : maxima) {
    const double here = at(h, b);
    if (here - at(h, b - 1) > omega || here - at(h, b + 1) > omega) out.push_back(b);
  }
  return out;
}

SliceRange grow_slice(const std::vector<double>& h, int peak) {
  int lo = peak, hi = peak;
  while (lo - 1 >= 1 && at(h, lo - 1) > 0 && at(h, lo - 1) <= at(h, lo)) --lo;
  while (hi + 1 < static_cast<int>(h.size()) && at(h, hi + 1) > 0 && at(h, hi + 1) <= at(h, hi)) ++hi;
  return {static_cast<uint32_t>(lo), static_cast<uint32_t>(hi)};
}

std::vector<SliceRange> histogram_slices(std::span<const uint32_t> histogram, double omega, int max_slices,
                                         bool over_maxima) {
  const std::vector<double> h = fill_empty_bins(histogram);
  const std::vector<int> maxima = local_maxima(h);
  std::vector<int> peaks = over_maxima ? second_order_maxima(h, maxima, omega) : steep_maxima(h, maxima, omega);
  std::stable_sort(peaks.begin(), peaks.end(),
                   [&](int a, int b) { return h[static_cast<size_t>(a)] > h[static_cast<size_t>(b)]; });
  if (peaks.size() > static_cast<size_t>(max_slices)) peaks.resize(static_cast<size_t>(max_slices));
  std::vector<SliceRange> out;
  out.reserve(peaks.size());
  for (int p : peaks) out.push_back(grow_slice(h, p));
  return out;
}

}  // namespace vkp::slices
