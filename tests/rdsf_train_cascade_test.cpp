// Soft-cascade thresholds and the operating point: the requested fraction of positives survives
// every stage, and the threshold lets through at most the requested share of negatives.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "train/rdsf/soft_cascade.h"

namespace vkp::rdsf {
namespace {

// Random-walk running sums drifting upwards, like positives' sums under a boosted classifier.
std::vector<float> walks(int n, int weak, unsigned seed) {
  std::mt19937 g(seed);
  std::normal_distribution<float> step(0.3f, 0.6f);
  std::vector<float> s(static_cast<size_t>(n) * weak);
  for (int i = 0; i < n; ++i) {
    float sum = 0;
    for (int t = 0; t < weak; ++t) s[static_cast<size_t>(i) * weak + t] = sum += step(g);
  }
  return s;
}

int survivors(const std::vector<float>& sums, int n, int weak, const std::vector<float>& reject) {
  int alive = 0;
  for (int i = 0; i < n; ++i) {
    bool ok = true;
    for (int t = 0; t < weak && ok; ++t) ok = !(sums[static_cast<size_t>(i) * weak + t] < reject[t]);
    alive += ok;
  }
  return alive;
}

TEST(RdsfTrainCascade, KeepsTheRequestedFractionOfPositives) {
  const int n = 2000, weak = 30;
  const auto sums = walks(n, weak, 1);
  for (double keep : {0.9, 0.995, 1.0}) {
    const auto r = rejection_thresholds(sums, n, weak, {keep, 0.0, 0.0});
    ASSERT_EQ(r.size(), static_cast<size_t>(weak));
    const int alive = survivors(sums, n, weak, r);
    EXPECT_GE(alive, static_cast<int>(std::ceil(keep * n))) << keep;
    // Tight: without the margin the thresholds are attained by kept positives, so they reject
    // something whenever fewer than all positives are kept.
    if (keep < 1.0) {
      EXPECT_LT(alive, n) << keep;
    }
  }
}

TEST(RdsfTrainCascade, MarginLowersEveryThreshold) {
  const auto sums = walks(500, 10, 2);
  const auto a = rejection_thresholds(sums, 500, 10, {0.99, 0.0, 0.0});
  const auto b = rejection_thresholds(sums, 500, 10, {0.99, 0.25, 0.0});
  for (int t = 0; t < 10; ++t) EXPECT_FLOAT_EQ(b[t], a[t] - 0.25f);
}

TEST(RdsfTrainCascade, ThresholdsAreTheMinimaOfTheKeptPositives) {
  // 4 positives, 2 weak; final scores 3, 1, 2, -5: keeping 75% drops the last one.
  const std::vector<float> sums = {1, 3, -1, 1, 0.5f, 2, -2, -5};
  const auto r = rejection_thresholds(sums, 4, 2, {0.75, 0.0, 0.0});
  EXPECT_FLOAT_EQ(r[0], -1.0f);
  EXPECT_FLOAT_EQ(r[1], 1.0f);
}

TEST(RdsfTrainCascade, LossBudgetRaisesThresholdsAndRejectsAtMostThatShare) {
  const int n = 2000, weak = 30;
  const auto sums = walks(n, weak, 3);
  const auto minima = rejection_thresholds(sums, n, weak, {1.0, 0.0, 0.0});
  for (double loss : {0.01, 0.05}) {
    const auto r = rejection_thresholds(sums, n, weak, {1.0, 0.0, loss});
    const int lost = n - survivors(sums, n, weak, r);
    EXPECT_LE(lost, static_cast<int>(loss * n)) << loss;
    EXPECT_GT(lost, static_cast<int>(0.5 * loss * n)) << loss << ": the budget should be mostly used";
    for (int t = 0; t < weak; ++t) EXPECT_GT(r[t], minima[t]) << loss << " stage " << t;
  }
}

TEST(RdsfTrainCascade, CheckpointsRejectOnlyAtPowersOfTwoAndCutDeeper) {
  const int n = 2000, weak = 40;
  const auto sums = walks(n, weak, 4);
  CascadeOptions every{1.0, 0.0, 0.02}, checkpoints{1.0, 0.0, 0.02, true};
  const auto a = rejection_thresholds(sums, n, weak, every);
  const auto b = rejection_thresholds(sums, n, weak, checkpoints);
  for (int t = 0; t < weak; ++t) {
    const bool check = t + 1 == 4 || t + 1 == 8 || t + 1 == 16 || t + 1 == 32;
    EXPECT_EQ(rejects_at(t, checkpoints), check) << t;
    if (!check) EXPECT_TRUE(std::isinf(b[t]) && b[t] < 0) << t;
    else EXPECT_GT(b[t], a[t]) << "stage " << t << ": fewer stages share the budget";
  }
  EXPECT_LE(n - survivors(sums, n, weak, b), static_cast<int>(0.02 * n));
}

TEST(RdsfTrainCascade, OperatingPointAllowsAtMostTheRateOfNegatives) {
  std::vector<float> neg(200);
  for (int i = 0; i < 200; ++i) neg[i] = static_cast<float>(i);
  const std::vector<float> pos = {196.0f, 197.5f, 198.0f, 300.0f};
  const OperatingPoint p = at_false_positive_rate(pos, neg, 0.01);
  EXPECT_FLOAT_EQ(p.threshold, 197.0f);  // only 198 and 199 are above it: 2 of 200 = 1%
  EXPECT_DOUBLE_EQ(p.false_positive_rate, 0.01);
  EXPECT_DOUBLE_EQ(p.detection_rate, 0.75);
}

TEST(RdsfTrainCascade, TiesAtTheThresholdCountAsNegative) {
  const std::vector<float> neg(100, 1.0f);
  const std::vector<float> pos = {1.0f, 2.0f};
  const OperatingPoint p = at_false_positive_rate(pos, neg, 0.01);
  EXPECT_DOUBLE_EQ(p.false_positive_rate, 0.0);
  EXPECT_DOUBLE_EQ(p.detection_rate, 0.5);
}

TEST(RdsfTrainCascade, RefusesEmptyInput) {
  EXPECT_THROW(at_false_positive_rate({}, std::vector<float>{1.0f}, 0.01), Error);
  EXPECT_THROW(rejection_thresholds({}, 0, 3, {}), Error);
}

}  // namespace
}  // namespace vkp::rdsf
