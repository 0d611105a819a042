// The training feature table against the scoring kernel: S as a dot product of square-rooted
// histograms equals the kernel's Bhattacharyya coefficient, and a model's running sum read off
// the table (with and without occlusion weighting) equals what rdsf_score computes.
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "train/rdsf/rdsf_feature_table.h"
#include "engine/rdsf/rdsf_rectangles.h"
#include "kernels_cpu/depth_quantize.h"
#include "kernels_cpu/integral_histogram.h"
#include "kernels_cpu/rdsf_score.h"
#include "kernels_cpu/rect_histogram.h"

namespace vkp::rdsf {
namespace {

struct Frame {
  IntegralHistogramShape shape;
  std::vector<uint32_t> integral;
  IntegralHistogramView view() const { return {shape, integral}; }
};

// A background at 5 m, a "person" slab at 3 m, a near occluder at 1.5 m, and holes.
Frame make_frame(const Model& m, int w, int h, int step = 1) {
  std::mt19937 g(9);
  std::vector<float> depth(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float z = 5.0f + std::uniform_real_distribution<float>(-0.2f, 0.2f)(g);
      if (x > 30 && x < 60 && y > 10) z = 3.0f + 0.01f * (y % 7);
      if (x > 40 && x < 50 && y > 40) z = 1.5f;
      if ((x * 7 + y * 3) % 23 == 0) z = NAN;
      depth[static_cast<size_t>(y) * w + x] = z;
    }
  Frame f{{w, h, m.binning.bins, step}, {}};
  std::vector<uint8_t> bins((depth.size() + 3) / 4 * 4);
  cpu::depth_quantize(depth, m.binning, bins);
  f.integral.resize(f.shape.words());
  cpu::integral_histogram(bins, f.shape, f.integral);
  return f;
}

Model random_model(int weak, unsigned seed) {
  std::mt19937 g(seed);
  Model m;
  for (int t = 0; t < weak; ++t) {
    const auto [a, b] = pair_of(std::uniform_int_distribution<int>(0, kPairs - 1)(g));
    WeakClassifier w{static_cast<uint16_t>(a), static_cast<uint16_t>(b), std::vector<float>(m.lut_bins)};
    for (float& v : w.lut) v = std::uniform_real_distribution<float>(-1, 1)(g);
    m.weak.push_back(w);
  }
  return m;
}

std::vector<WindowCells> windows(const Model& m) {
  // Inside the image, straddling its left and bottom edges, and one far behind the occluder.
  return {window_cells({28, 5, 36, 80}, 3.0f, m), window_cells({-10, 20, 40, 100}, 3.0f, m),
          window_cells({20, 0, 50, 110}, 5.0f, m)};
}

TEST(RdsfTrainFeatures, DotProductOfRootedHistogramsIsTheKernelsBhattacharyya) {
  const Model m;
  const Frame f = make_frame(m, 96, 80);
  const auto ws = windows(m);
  FeatureTable table(m.binning.bins);
  for (const auto& w : ws) table.add(f.view(), w);
  ASSERT_EQ(table.samples(), 3);
  const auto& rects = rectangles();
  std::mt19937 g(2);
  std::vector<uint32_t> ca(m.binning.bins), cb(m.binning.bins);
  std::vector<float> column(3);
  for (int k = 0; k < 300; ++k) {
    const auto [a, b] = pair_of(std::uniform_int_distribution<int>(0, kPairs - 1)(g));
    table.pair_values(a, b, column);
    for (int i = 0; i < 3; ++i) {
      const auto& w = ws[i];
      auto counts = [&](int r, std::vector<uint32_t>& out) {
        const CellRect& c = rects[r];
        f.view().rect_counts(cpu::clip_rect({w.col[c.cx], w.row[c.cy], w.col[c.cx + c.s], w.row[c.cy + c.s]}, f.shape), out);
      };
      counts(a, ca);
      counts(b, cb);
      EXPECT_NEAR(table.pair_value(i, a, b), cpu::bhattacharyya(ca, cb), 2e-6) << a << "," << b;
      EXPECT_EQ(column[i], table.pair_value(i, a, b));
    }
  }
}

// Model::relative_bins and the integral's lattice step (the occlusion rate's areas are the
// pixels counted, the rectangles' edges on the lattice).
class RdsfTrainFeaturesRange : public testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(RdsfTrainFeaturesRange, RunningSumsAgreeWithTheScoringKernel) {
  Model m = random_model(40, 4);
  m.relative_bins = std::get<0>(GetParam());
  const Frame f = make_frame(m, 96, 80, std::get<1>(GetParam()));
  const auto ws = windows(m);
  ASSERT_GT(ws[2].occluding_bins, 0u);  // the 5 m window sees the 1.5 m occluder as occluding
  FeatureTable table(m.binning.bins);
  for (const auto& w : ws) table.add(f.view(), w);
  const auto packed = pack_weak_classifiers(m);
  for (bool occlusion : {false, true}) {
    std::vector<WindowScore> scores(ws.size());
    cpu::rdsf_score(f.integral, f.shape, ws, packed, {static_cast<int>(ws.size()), 40, m.lut_bins, occlusion}, scores);
    std::vector<float> sums(40);
    for (int i = 0; i < 3; ++i) {
      table.running_sums(m, i, occlusion, sums);
      EXPECT_EQ(scores[i].evaluated, 40u);
      EXPECT_NEAR(sums.back(), scores[i].score, 1e-3) << "window " << i << " occlusion " << occlusion;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Histograms, RdsfTrainFeaturesRange,
                         testing::Values(std::tuple{0, 1}, std::tuple{2, 1}, std::tuple{5, 1}, std::tuple{0, 2},
                                         std::tuple{0, 3}, std::tuple{2, 4}),
                         [](const testing::TestParamInfo<std::tuple<int, int>>& p) {
                           const int relative = std::get<0>(p.param);
                           return (relative ? "Relative" + std::to_string(relative) : std::string("Absolute")) +
                                  "Step" + std::to_string(std::get<1>(p.param));
                         });

TEST(RdsfTrainFeatures, OcclusionRateCountsOccludingBinsOverBothAreas) {
  const Model m;
  const Frame f = make_frame(m, 96, 80);
  FeatureTable table(m.binning.bins);
  table.add(f.view(), window_cells({20, 0, 50, 110}, 5.0f, m));
  // Rectangle 0 is cell (0,0), s = 1; compare with a direct count of the bins in front.
  const WindowCells w = window_cells({20, 0, 50, 110}, 5.0f, m);
  const auto& rects = rectangles();
  const int a = 0, b = kRectangles - 1;
  uint32_t occluded = 0, area = 0;
  for (int r : {a, b}) {
    const CellRect& c = rects[r];
    const PixelRect px = cpu::clip_rect({w.col[c.cx], w.row[c.cy], w.col[c.cx + c.s], w.row[c.cy + c.s]}, f.shape);
    std::vector<uint32_t> counts(m.binning.bins);
    f.view().rect_counts(px, counts);
    for (uint32_t n = 0; n < w.occluding_bins; ++n) occluded += counts[n];
    area += px.area();
  }
  ASSERT_GT(occluded, 0u);
  EXPECT_FLOAT_EQ(table.occlusion_rate(0, a, b), static_cast<float>(occluded) / area);
}

}  // namespace
}  // namespace vkp::rdsf
