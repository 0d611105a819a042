#include "rdsf_search_support.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <vkpeople/io.hpp>

#include "engine/rdsf/rdsf_rectangles.h"
#include "engine/rdsf/rdsf_window.h"
#include "kernels_cpu/depth_quantize.h"
#include "kernels_cpu/integral_histogram.h"
#include "train/rdsf/rdsf_feature_table.h"

namespace vkp::test {

rdsf::SqrtHistograms SearchTable::view() const {
  rdsf::SqrtHistograms v{bins, samples, {}};
  for (const auto& r : q) v.rectangles.emplace_back(r);
  return v;
}

SearchTable random_search_table(int rectangles, int bins, int samples, uint64_t seed) {
  std::mt19937_64 rng(seed);
  SearchTable t{bins, samples, std::vector<std::vector<float>>(rectangles, std::vector<float>(size_t(samples) * bins)), {}};
  std::uniform_int_distribution<int> occupied(0, 4), bin(0, bins - 1), count(1, 400);
  std::vector<int> c(bins);
  for (int r = 0; r < rectangles; ++r)
    for (int i = 0; i < samples; ++i) {
      std::fill(c.begin(), c.end(), 0);
      const int k = occupied(rng);  // 0: an empty rectangle (no reading), q all zero
      for (int j = 0; j < k; ++j) c[bin(rng)] += count(rng);
      int total = 0;
      for (int v : c) total += v;
      for (int n = 0; n < bins && total > 0; ++n)
        t.q[r][size_t(i) * bins + n] =
            std::round(std::sqrt(static_cast<float>(c[n]) / total) * rdsf::kSqrtOne) / rdsf::kSqrtOne;
    }
  for (int i = 0; i < samples; ++i) t.labels.push_back(std::bernoulli_distribution(0.3)(rng) ? 1 : -1);
  return t;
}

SearchTable five_people_table(const std::string& pcd, int windows, uint64_t seed) {
  const DepthFrame f = load_depth_frame(pcd, std::nullopt);
  const rdsf::Model m;
  const IntegralHistogramShape shape{f.width, f.height, m.binning.bins};
  std::vector<uint8_t> bins((f.depth_m.size() + 3) / 4 * 4);
  cpu::depth_quantize(f.depth_m, m.binning, bins);
  std::vector<uint32_t> integral(shape.words());
  cpu::integral_histogram(bins, shape, integral);
  rdsf::FeatureTable table(m.binning.bins);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(-20, f.width - 20), y(-20, f.height - 60), w(20, f.width * 0.4), z(0.8, 6.0);
  SearchTable t{m.binning.bins, windows, {}, {}};
  for (int i = 0; i < windows; ++i) {
    const double ww = w(rng);
    table.add({shape, integral}, rdsf::window_cells({x(rng), y(rng), ww, ww * 3.0}, static_cast<float>(z(rng)), m));
    t.labels.push_back(i % 3 == 0 ? 1 : -1);
  }
  for (int r = 0; r < rdsf::kRectangles; ++r) {
    const auto s = table.sqrt_histograms(r);
    t.q.emplace_back(s.begin(), s.end());
  }
  return t;
}

std::vector<uint16_t> kernel_q(const SearchTable& t, int first, int count, int block_samples) {
  std::vector<uint16_t> out(t.q.size() * t.bins * size_t(block_samples), 0);
  for (size_t r = 0; r < t.q.size(); ++r)
    for (int i = 0; i < count; ++i)
      for (int n = 0; n < t.bins; ++n)
        out[(r * t.bins + n) * block_samples + i] = static_cast<uint16_t>(
            std::clamp(t.q[r][size_t(first + i) * t.bins + n], 0.0f, 1.0f) * rdsf::kSqrtOne + 0.5f);
  return out;
}

std::vector<std::pair<int, int>> pairs_of(int rectangles) {
  std::vector<std::pair<int, int>> out;
  for (int a = 0; a < rectangles; ++a)
    for (int b = a + 1; b < rectangles; ++b) out.emplace_back(a, b);
  return out;
}

}  // namespace vkp::test
