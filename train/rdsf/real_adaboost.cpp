#include "train/rdsf/real_adaboost.h"

#include "engine/rdsf/rdsf_model.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace vkp::rdsf {

int lut_bin(float s, int bins) {
  const int k = static_cast<int>(s * static_cast<float>(bins));
  return std::clamp(k, 0, bins - 1);
}

BinWeights bin_weights(std::span<const float> values, std::span<const int8_t> labels,
                       std::span<const double> weights, int bins) {
  BinWeights w{std::vector<double>(bins, 0.0), std::vector<double>(bins, 0.0)};
  for (size_t i = 0; i < values.size(); ++i) {
    const int k = lut_bin(values[i], bins);
    (labels[i] > 0 ? w.pos : w.neg)[k] += weights[i];
  }
  return w;
}

double z_value(const BinWeights& w) {
  double z = 0.0;
  for (size_t k = 0; k < w.pos.size(); ++k) z += std::sqrt(w.pos[k] * w.neg[k]);
  return 2.0 * z;
}

std::vector<float> lut_from(const BinWeights& w, double epsilon) {
  std::vector<float> lut(w.pos.size());
  for (size_t k = 0; k < lut.size(); ++k)
    lut[k] = static_cast<float>(0.5 * std::log((w.pos[k] + epsilon) / (w.neg[k] + epsilon)));
  return lut;
}

namespace {

std::vector<double> initial_weights(std::span<const int8_t> labels) {
  size_t pos = 0;
  for (int8_t y : labels) pos += y > 0;
  const size_t neg = labels.size() - pos;
  require(pos > 0 && neg > 0, "Real AdaBoost: needs positives and negatives (have " + std::to_string(pos) + " and " +
                                  std::to_string(neg) + ")");
  std::vector<double> w(labels.size());
  for (size_t i = 0; i < w.size(); ++i) w[i] = labels[i] > 0 ? 0.5 / pos : 0.5 / neg;
  return w;
}

}  // namespace

BoostResult real_adaboost(const FeatureSource& src, FeatureSearch& search, std::span<const int8_t> labels,
                          const BoostOptions& o, const std::function<void(int, const BoostResult&)>& progress,
                          const AfterRound& after_round) {
  const int n = src.samples();
  require(static_cast<int>(labels.size()) == n, "Real AdaBoost: labels and samples differ in number");
  require(search.features() == src.features(), "Real AdaBoost: the search and the source differ in features");
  require(o.rounds >= 1 && o.lut_bins >= 2, "Real AdaBoost: rounds must be >= 1, lut_bins >= 2");
  require(o.shrinkage > 0 && o.shrinkage <= 1, "Real AdaBoost: shrinkage must be in (0, 1]");
  const double eps = o.epsilon > 0 ? o.epsilon : 0.5 / n;
  std::vector<double> w = initial_weights(labels);
  std::vector<float> values(n);
  std::vector<double> sum(n, 0.0);
  BoostResult result;
  for (int round = 0; round < o.rounds; ++round) {
    const FeatureSearch::Found best = search.best(w);
    require(best.feature >= 0 && best.feature < src.features(), "Real AdaBoost: the search found no feature");
    src.values(best.feature, values);
    WeakLut weak{best.feature, lut_from(bin_weights(values, labels, w, o.lut_bins), eps), best.z};
    for (float& h : weak.lut) h = static_cast<float>(h * o.shrinkage);
    double norm = 0.0;
    size_t wrong = 0;
    for (int i = 0; i < n; ++i) {
      const double h = lut_value(weak.lut, values[i]);
      w[i] *= std::exp(-labels[i] * h);
      norm += w[i];
      sum[i] += h;
      wrong += (sum[i] > 0) != (labels[i] > 0);
    }
    for (double& v : w) v /= norm;
    result.weak.push_back(std::move(weak));
    result.training_error.push_back(static_cast<double>(wrong) / n);
    if (after_round) {
      after_round(round, result, w);
      double left = 0.0;
      for (double v : w) left += v;
      require(left > 0, "Real AdaBoost: after_round removed every sample");
      for (double& v : w) v /= left;
    }
    if (progress) progress(round, result);
  }
  return result;
}

}  // namespace vkp::rdsf
