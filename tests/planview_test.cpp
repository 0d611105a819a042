// Seed 004's host steps on hand-made inputs: Fourier descriptors of shapes whose descriptors are
// known, density valleys and blobs, the head-and-shoulder silhouette, and the model's SVM and file.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>
#include <random>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/planview/density_blobs.h"
#include "engine/planview/fourier_descriptors.h"
#include "engine/planview/planview_model.h"
#include "engine/planview/silhouette.h"
#include "test_support.h"

namespace vkp::planview {
namespace {

std::vector<Eigen::Vector2d> circle(double radius, int vertices, const Eigen::Vector2d& centre = {0, 0}) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < vertices; ++i) {
    const double a = 2 * std::numbers::pi * i / vertices;
    out.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return out;
}

std::vector<Eigen::Vector2d> square(double half, const Eigen::Vector2d& centre = {0, 0}) {
  return {centre + Eigen::Vector2d(half, half), centre + Eigen::Vector2d(-half, half),
          centre + Eigen::Vector2d(-half, -half), centre + Eigen::Vector2d(half, -half)};
}

TEST(PlanViewFourier, EqualArcSamplesOfASquareAreItsCornersAndMidpoints) {
  const auto s = sample_equal_arc(square(1), 8);
  ASSERT_EQ(s.size(), 8u);
  const Eigen::Vector2d want[] = {{1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  for (int i = 0; i < 8; ++i) EXPECT_LT((s[static_cast<size_t>(i)] - want[i]).norm(), 1e-12) << i;
  EXPECT_THROW(sample_equal_arc({{1, 1}, {1, 1}}, 8), Error);
  EXPECT_THROW(sample_equal_arc(square(1), 0), Error);
}

TEST(PlanViewFourier, ACircleHasOnlyItsDcTerm) {
  const auto f = fourier_descriptors(circle(0.3, 720));
  ASSERT_EQ(f.size(), 16u);
  for (double v : f) EXPECT_LT(v, 1e-4);
}

// A square's centroid distance repeats four times around it: only the harmonics 4, 8, 12, 16 are
// there, with the values of its signature, sqrt(1 + (1 - j/4)^2) along each side.
TEST(PlanViewFourier, ASquareHasEveryFourthHarmonicWithItsKnownValues) {
  std::vector<double> r;
  for (int side = 0; side < 4; ++side)
    for (int j = 0; j < 8; ++j) r.push_back(std::hypot(1.0, 1.0 - j / 4.0));
  const auto fd = [&](int k) {
    std::complex<double> s = 0;
    for (int t = 0; t < 32; ++t) s += r[static_cast<size_t>(t)] * std::polar(1.0, -2 * std::numbers::pi * t * k / 32);
    return std::abs(s) / 32;
  };
  const auto f = fourier_descriptors(square(1));
  ASSERT_EQ(f.size(), 16u);
  for (int k = 1; k <= 16; ++k) {
    if (k % 4 == 0) {
      EXPECT_NEAR(f[static_cast<size_t>(k - 1)], fd(k) / fd(0), 1e-12) << k;
      EXPECT_GT(f[static_cast<size_t>(k - 1)], 1e-3) << k;
    } else {
      EXPECT_LT(f[static_cast<size_t>(k - 1)], 1e-12) << k;
    }
  }
}

TEST(PlanViewFourier, DescriptorsDoNotChangeWithPositionSizeOrStart) {
  std::vector<Eigen::Vector2d> shape = {{0, 0}, {3, 0}, {3, 1}, {2, 2.5}, {1, 1}, {0, 1}};
  const auto f = fourier_descriptors(shape);
  std::vector<Eigen::Vector2d> moved;
  for (const auto& p : shape) moved.push_back(2.5 * p + Eigen::Vector2d(7, -4));
  const auto g = fourier_descriptors(moved);
  for (size_t k = 0; k < f.size(); ++k) EXPECT_NEAR(f[k], g[k], 1e-9) << k;
  // Started at another vertex whose arc position is a whole number of samples along: the same
  // samples in another order, and the magnitudes do not see the shift.
  const auto sq = fourier_descriptors(square(1));
  const auto shifted = fourier_descriptors({{-1, 1}, {-1, -1}, {1, -1}, {1, 1}});
  for (size_t k = 0; k < sq.size(); ++k) EXPECT_NEAR(sq[k], shifted[k], 1e-12) << k;
}

TEST(PlanViewBlobs, TheDeepestValleyBetweenTwoPeaks) {
  EXPECT_EQ(deepest_valley({1, 5, 5, 1, 5, 5, 1}, 0.6, 1), 3);
  EXPECT_EQ(deepest_valley({1, 5, 5, 4, 5, 5, 1}, 0.6, 1), -1);  // too shallow
  EXPECT_EQ(deepest_valley({1, 2, 3, 4, 5, 6, 7}, 0.6, 1), -1);  // no minimum
  EXPECT_EQ(deepest_valley({5, 1, 5, 5, 5, 5, 5}, 0.6, 3), -1);  // too near the end
  EXPECT_EQ(deepest_valley({4, 5, 0, 5, 5, 1, 5, 5}, 0.6, 2), 2);  // the deeper of two
}

cv::Mat empty_grid() { return cv::Mat::zeros(100, 100, CV_32F); }
void fill(cv::Mat& g, int r0, int c0, int rows, int cols, float v) { g(cv::Rect(c0, r0, cols, rows)).setTo(v); }

TEST(PlanViewBlobs, SeparateBodiesTouchingBodiesAndWalls) {
  BlobParams p;
  cv::Mat g = empty_grid();
  fill(g, 10, 10, 4, 9, 0.02f);   // a body 0.45 m wide (0.05 m cells)
  fill(g, 40, 10, 4, 9, 0.02f);   // another, far from it
  fill(g, 70, 10, 4, 9, 0.02f);   // two touching side by side, joined by a thin low bridge
  fill(g, 70, 21, 4, 9, 0.02f);
  fill(g, 71, 19, 2, 2, 0.004f);
  fill(g, 90, 5, 3, 80, 0.03f);   // a wall 4 m long
  const auto blobs = find_blobs(g, 0.05, 0.0, 0.0, p);
  ASSERT_EQ(blobs.size(), 4u);
  for (const Blob& b : blobs) {
    EXPECT_NEAR(b.width_m, 0.5, 0.11);
    EXPECT_GT(b.mass_m2, p.min_mass_m2);
  }
  // The touching pair: one blob each, either side of the bridge.
  int in_pair = 0;
  for (const Blob& b : blobs)
    if (b.centroid.y() > 3.4 && b.centroid.y() < 3.8) ++in_pair;
  EXPECT_EQ(in_pair, 2);
}

TEST(PlanViewBlobs, ThinAndLightBlobsAreDropped) {
  BlobParams p;
  cv::Mat g = empty_grid();
  fill(g, 10, 10, 2, 2, 0.02f);  // 0.08 x 0.02 = 0.0016 m^2: a pole, below min_mass
  const auto blobs = find_blobs(g, 0.05, 0.0, 0.0, p);
  EXPECT_TRUE(blobs.empty());
}

// Head (a disc 0.1 m in radius, its top at 1.8 m), neck, shoulders 0.44 m wide from 1.45 m, torso
// down to 0.9 m, as readings 5 mm apart on the plane.
std::vector<Eigen::Vector2d> upper_body() {
  std::vector<Eigen::Vector2d> pts;
  for (double y = 0.9; y <= 1.8; y += 0.005)
    for (double x = -0.3; x <= 0.3; x += 0.005) {
      const bool head = std::hypot(x, y - 1.7) <= 0.1;
      const bool neck = std::abs(x) <= 0.05 && y >= 1.55 && y <= 1.62;
      const bool body = std::abs(x) <= 0.22 && y <= 1.55 && (y <= 1.45 || std::abs(x) <= 0.22 - (y - 1.45));
      if (head || neck || body) pts.emplace_back(x, y);
    }
  return pts;
}

TEST(PlanViewSilhouette, KeepsTheTopFortyCentimetresWhateverTheHeight) {
  for (const double lift : {0.0, 0.25}) {
    std::vector<Eigen::Vector2d> pts = upper_body();
    for (auto& p : pts) p.y() += lift;
    pts.emplace_back(0.0, 2.5 + lift);  // a stray reading far above: not part of the body
    const Silhouette s = extract_silhouette(pts, 0.005);
    ASSERT_TRUE(s.valid());
    EXPECT_NEAR(s.top_m, 1.8 + lift, 0.015);
    double lo = 1e9, hi = -1e9, left = 1e9, right = -1e9;
    for (const auto& q : s.contour) lo = std::min(lo, q.y()), hi = std::max(hi, q.y()), left = std::min(left, q.x()), right = std::max(right, q.x());
    EXPECT_NEAR(hi - lo, 0.4, 0.025);
    EXPECT_NEAR(right - left, 0.44, 0.03);
  }
}

TEST(PlanViewSilhouette, TooFewReadingsGiveNoShape) {
  EXPECT_FALSE(extract_silhouette({{0, 1}, {0.01, 1}}, 0.01).valid());
  EXPECT_FALSE(extract_silhouette({}, 0.01).valid());
}

// One support vector per class, unit weights: the decisions are known in closed form.
Model hand_model() {
  Model m;
  m.scale_min.assign(16, 0.0);
  m.scale_max.assign(16, 1.0);
  m.svm.gamma = 0.5;
  for (int c = 0; c < 3; ++c) m.svm.support_vectors.push_back(std::vector<double>(16, c - 1.0));  // -1, 0, 1
  int k = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j, ++k) {
      DecisionFunction f;
      f.classes[0] = i;
      f.classes[1] = j;
      f.rho = 0;
      f.alpha = {1.0, -1.0};
      f.index = {i, j};
      m.svm.decisions.push_back(f);
    }
  return m;
}

TEST(PlanViewModel, DecisionsVotesAndScoreByHand) {
  const Model m = hand_model();
  const std::vector<double> at_profile(16, 1.0);
  // f(0, 2) = K(sv0, x) - K(sv2, x) = exp(-0.5 * 16 * 4) - 1.
  EXPECT_NEAR(m.svm.decision(m.svm.decisions[1], at_profile), std::exp(-32.0) - 1.0, 1e-12);
  EXPECT_EQ(m.classify(at_profile), kProfile);
  EXPECT_EQ(m.classify(std::vector<double>(16, -1.0)), kNegative);
  EXPECT_EQ(m.classify(std::vector<double>(16, 0.0)), kFrontal);
  int cls = -1;
  EXPECT_NEAR(m.person_score(at_profile, &cls), 1.0 - std::exp(-32.0), 1e-12);
  EXPECT_EQ(cls, kProfile);
  EXPECT_LT(m.person_score(std::vector<double>(16, -1.0)), 0.0);
  // Scaling: [min, max] -> [-1, 1].
  EXPECT_EQ(m.scaled(std::vector<double>(16, 0.5)), std::vector<double>(16, 0.0));
}

TEST(PlanViewModel, FileRoundTripAndRefusals) {
  const auto dir = test::temp_dir("planview-model");
  const std::string path = (dir / "m.json").string();
  Model m = hand_model();
  m.detection_threshold = 0.25;
  write_model(path, m);
  const Model back = read_model(path);
  EXPECT_EQ(back.svm.support_vectors, m.svm.support_vectors);
  EXPECT_EQ(back.svm.decisions[2].index, m.svm.decisions[2].index);
  EXPECT_DOUBLE_EQ(back.detection_threshold, 0.25);
  EXPECT_EQ(back.classify(std::vector<double>(16, 1.0)), kProfile);

  const std::string text = read_file_bytes(path);
  const auto refused = [&](const std::string& from, const std::string& to, const std::string& names) {
    std::string t = text;
    const size_t at = t.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    try {
      parse_model(t, "bad.json");
      ADD_FAILURE() << "accepted: " << to;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
    }
  };
  refused("\"contour_samples\": 32", "\"contour_samples\": 31", "contour_samples");
  refused("\"contour_samples\": 32", "\"contour_samples\": 4294967328", "contour_samples");
  refused("\"gamma\": 0.5", "\"gamma\": -1", "svm.gamma");
  refused("\"threshold_m2\": 0.01", "\"threshold_m2\": \"x\"", "threshold_m2");
  refused("\"format\": \"vkpeople-planview\"", "\"format\": \"vkpeople-rdsf\"", "not a vkpeople-planview model");
  refused("\"kernel\": \"rbf\"", "\"kernel\": \"linear\"", "svm.kernel");
  refused("\"detection_threshold\": 0.25", "\"detection_threshold\": 1e400", "bad.json");
}

}  // namespace
}  // namespace vkp::planview
