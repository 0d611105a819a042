// Real AdaBoost as built for RDSF training: the per-bin formula on a hand-worked example, the
// interpolated read identical to the scoring kernel's, and boosting on synthetic problems where
// one feature is informative (searched here by brute force; tests/rdsf_pair_search_test.cpp holds
// the trainer's search to it).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "train/rdsf/real_adaboost.h"
#include "kernels_cpu/rdsf_score.h"

namespace vkp::rdsf {
namespace {

// Features as columns of a matrix, samples x features.
class MatrixSource final : public FeatureSource {
 public:
  MatrixSource(int samples, int features) : n_(samples), f_(features), v_(static_cast<size_t>(samples) * features) {}
  int samples() const override { return n_; }
  int features() const override { return f_; }
  void values(int feature, std::span<float> out) const override {
    for (int i = 0; i < n_; ++i) out[i] = at(i, feature);
  }
  float& at(int i, int f) { return v_[static_cast<size_t>(i) * f_ + f]; }
  float at(int i, int f) const { return v_[static_cast<size_t>(i) * f_ + f]; }

 private:
  int n_, f_;
  std::vector<float> v_;
};

// Every feature, Z in double from the float values.
class BruteForceSearch final : public FeatureSearch {
 public:
  BruteForceSearch(const FeatureSource& src, std::span<const int8_t> labels, int bins)
      : src_(src), labels_(labels), bins_(bins) {}
  int features() const override { return src_.features(); }
  Found best(std::span<const double> weights) override {
    Found best{-1, 1e300};
    std::vector<float> v(src_.samples());
    for (int f = 0; f < src_.features(); ++f) {
      src_.values(f, v);
      const double z = z_value(bin_weights(v, labels_, weights, bins_));
      if (z < best.z) best = {f, z};
    }
    return best;
  }

 private:
  const FeatureSource& src_;
  std::span<const int8_t> labels_;
  int bins_;
};

BoostResult boost(const FeatureSource& src, std::span<const int8_t> labels, const BoostOptions& o) {
  BruteForceSearch search(src, labels, o.lut_bins);
  return real_adaboost(src, search, labels, o);
}

TEST(RdsfTrainBoost, BinWeightsZAndLutFollowTheFormulaOnAHandWorkedExample) {
  // 4 bins over [0, 1]: 0.1, 0.1 -> bin 0; 0.3 -> bin 1; 0.6 -> bin 2; 0.9, 1.0 -> bin 3.
  const std::vector<float> v = {0.1f, 0.1f, 0.3f, 0.6f, 0.9f, 1.0f};
  const std::vector<int8_t> y = {1, -1, 1, -1, -1, 1};
  const std::vector<double> w(6, 1.0 / 6);
  const BinWeights b = bin_weights(v, y, w, 4);
  EXPECT_EQ(b.pos, (std::vector<double>{1.0 / 6, 1.0 / 6, 0, 1.0 / 6}));
  EXPECT_EQ(b.neg, (std::vector<double>{1.0 / 6, 0, 1.0 / 6, 1.0 / 6}));
  // Z = 2 (sqrt(1/36) + 0 + 0 + sqrt(1/36)) = 2/3.
  EXPECT_NEAR(z_value(b), 2.0 / 3, 1e-12);
  // h = ½ ln((W+ + ε)/(W− + ε)), ε = 0.01: 0, ½ ln(17.6667) = 1.435840, −1.435840, 0.
  const std::vector<float> lut = lut_from(b, 0.01);
  ASSERT_EQ(lut.size(), 4u);
  EXPECT_FLOAT_EQ(lut[0], 0.0f);
  EXPECT_NEAR(lut[1], 1.435840f, 1e-5);
  EXPECT_NEAR(lut[2], -1.435840f, 1e-5);
  EXPECT_FLOAT_EQ(lut[3], 0.0f);
}

// Trainer and kernels read tables through rdsf::lut_value; at a bin centre it is that bin's
// value, between centres it stays between the two neighbours, past the ends it is clamped.
TEST(RdsfTrainBoost, InterpolatedReadHitsBinCentresAndStaysBetweenNeighbours) {
  std::mt19937 g(5);
  std::uniform_real_distribution<float> u(-3, 3);
  for (int bins : {2, 7, 32}) {
    std::vector<float> lut(bins);
    for (float& x : lut) x = u(g);
    for (int k = 0; k < bins; ++k)
      EXPECT_NEAR(lut_value(lut, (k + 0.5f) / bins), lut[k], 1e-5f) << "bins " << bins << " centre " << k;
    EXPECT_EQ(lut_value(lut, -0.1f), lut[0]);
    EXPECT_EQ(lut_value(lut, 1.5f), lut[bins - 1]);
    for (int i = 0; i < 1000; ++i) {
      const float s = std::uniform_real_distribution<float>(0.5f / bins, 1.0f - 0.5f / bins)(g);
      const int k = std::min(static_cast<int>(s * bins - 0.5f), bins - 2);
      const float v = lut_value(lut, s);
      EXPECT_GE(v, std::min(lut[k], lut[k + 1]) - 1e-5f) << "bins " << bins << " s " << s;
      EXPECT_LE(v, std::max(lut[k], lut[k + 1]) + 1e-5f) << "bins " << bins << " s " << s;
    }
  }
}

TEST(RdsfTrainBoost, LutBinPutsOneInTheLastBin) {
  EXPECT_EQ(lut_bin(0.0f, 32), 0);
  EXPECT_EQ(lut_bin(0.03124f, 32), 0);
  EXPECT_EQ(lut_bin(0.03126f, 32), 1);
  EXPECT_EQ(lut_bin(1.0f, 32), 31);
  EXPECT_EQ(lut_bin(-0.5f, 32), 0);
}

MatrixSource one_informative(int samples, int features, int informative, std::vector<int8_t>& labels) {
  std::mt19937 g(11);
  std::uniform_real_distribution<float> u(0, 1);
  MatrixSource m(samples, features);
  labels.resize(samples);
  for (int i = 0; i < samples; ++i) {
    labels[i] = i % 3 == 0 ? 1 : -1;
    for (int f = 0; f < features; ++f) m.at(i, f) = u(g);
    // Positives high, negatives low: separable by this feature alone.
    m.at(i, informative) = labels[i] > 0 ? 0.55f + 0.45f * u(g) : 0.45f * u(g);
  }
  return m;
}

TEST(RdsfTrainBoost, PicksTheInformativeFeatureAndDrivesTrainingErrorDown) {
  std::vector<int8_t> labels;
  const MatrixSource m = one_informative(600, 40, 23, labels);
  BoostOptions o;
  o.rounds = 15;
  o.lut_bins = 16;
  const BoostResult r = boost(m, labels, o);
  ASSERT_EQ(r.weak.size(), 15u);
  EXPECT_EQ(r.weak[0].feature, 23);
  EXPECT_LT(r.weak[0].z, 0.2);  // nearly pure bins
  EXPECT_EQ(r.training_error.back(), 0.0);
  // Its table says "person" above the gap and "not" below it.
  EXPECT_GT(lut_value(r.weak[0].lut, 0.8f), 1.0f);
  EXPECT_LT(lut_value(r.weak[0].lut, 0.2f), -1.0f);
}

TEST(RdsfTrainBoost, CombinesWeakFeaturesWhenNoneSeparatesAlone) {
  // Label = whether the mean of 3 features exceeds 0.5: each alone is a weak cue.
  std::mt19937 g(3);
  std::uniform_real_distribution<float> u(0, 1);
  const int n = 1000;
  MatrixSource m(n, 10);
  std::vector<int8_t> labels(n);
  for (int i = 0; i < n; ++i) {
    for (int f = 0; f < 10; ++f) m.at(i, f) = u(g);
    labels[i] = m.at(i, 1) + m.at(i, 4) + m.at(i, 7) > 1.5f ? 1 : -1;
  }
  BoostOptions o;
  o.rounds = 60;
  o.lut_bins = 16;
  const BoostResult r = boost(m, labels, o);
  for (int t = 0; t < 3; ++t) EXPECT_TRUE(r.weak[t].feature == 1 || r.weak[t].feature == 4 || r.weak[t].feature == 7);
  EXPECT_GT(r.training_error.front(), 0.15);
  EXPECT_LT(r.training_error.back(), 0.08);
}

TEST(RdsfTrainBoost, ShrinkageScalesTheFirstTableAndSlowsTheFit) {
  std::vector<int8_t> labels;
  const MatrixSource m = one_informative(600, 40, 23, labels);
  BoostOptions o;
  o.rounds = 3;
  o.lut_bins = 16;
  const BoostResult plain = boost(m, labels, o);
  o.shrinkage = 0.25;
  const BoostResult shrunk = boost(m, labels, o);
  // The first round sees the same weights, so it picks the same feature with a quarter of its table.
  ASSERT_EQ(shrunk.weak[0].feature, plain.weak[0].feature);
  for (size_t k = 0; k < plain.weak[0].lut.size(); ++k)
    EXPECT_FLOAT_EQ(shrunk.weak[0].lut[k], 0.25f * plain.weak[0].lut[k]);
  // The weights move less, so the second round's table is not the plain one's.
  EXPECT_NE(shrunk.weak[1].lut, plain.weak[1].lut);
  o.shrinkage = 0.0;
  EXPECT_THROW(boost(m, labels, o), Error);
}

TEST(RdsfTrainBoost, RefusesASingleClass) {
  MatrixSource m(4, 2);
  const std::vector<int8_t> labels(4, 1);
  EXPECT_THROW(boost(m, labels, BoostOptions{}), Error);
}

}  // namespace
}  // namespace vkp::rdsf
