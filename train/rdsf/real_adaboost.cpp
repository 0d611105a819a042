#include "train/rdsf/real_adaboost.h"

#include "engine/rdsf/rdsf_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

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

std::vector<int> candidate_pool(int features, int pool, uint64_t seed, int round) {
  std::vector<int> out;
  if (pool >= features) {
    out.resize(features);
    for (int f = 0; f < features; ++f) out[f] = f;
    return out;
  }
  // Robert Floyd's sampling: `pool` distinct draws, each round its own stream of the seed.
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(round) + 1);
  std::vector<char> taken(features, 0);
  for (int j = features - pool; j < features; ++j) {
    const int t = std::uniform_int_distribution<int>(0, j)(rng);
    const int pick = taken[t] ? j : t;
    taken[pick] = 1;
  }
  for (int f = 0; f < features; ++f)
    if (taken[f]) out.push_back(f);
  return out;
}

namespace {

struct Best {
  double z = std::numeric_limits<double>::infinity();
  int feature = -1;
};

// The smallest Z among candidates[begin, end); ties go to the lower feature index, so the result
// does not depend on how the candidates were split between threads.
Best search(const FeatureSource& src, std::span<const int> candidates, std::span<const int8_t> labels,
            std::span<const double> weights, int bins) {
  Best best;
  std::vector<float> values(src.samples());
  for (int f : candidates) {
    src.values(f, values);
    const double z = z_value(bin_weights(values, labels, weights, bins));
    if (z < best.z || (z == best.z && f < best.feature)) best = {z, f};
  }
  return best;
}

Best parallel_search(const FeatureSource& src, const std::vector<int>& pool, std::span<const int8_t> labels,
                     std::span<const double> weights, int bins, int threads) {
  threads = std::clamp(threads, 1, std::max(1, static_cast<int>(pool.size())));
  std::vector<Best> found(threads);
  std::vector<std::thread> workers;
  const size_t per = (pool.size() + threads - 1) / threads;
  for (int t = 0; t < threads; ++t) {
    const size_t begin = std::min(pool.size(), t * per), end = std::min(pool.size(), begin + per);
    const std::span<const int> part(pool.data() + begin, end - begin);
    workers.emplace_back([&, part, t] { found[t] = search(src, part, labels, weights, bins); });
  }
  for (auto& w : workers) w.join();
  Best best;
  for (const Best& b : found)
    if (b.feature >= 0 && (b.z < best.z || (b.z == best.z && b.feature < best.feature))) best = b;
  return best;
}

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

BoostResult real_adaboost(const FeatureSource& src, std::span<const int8_t> labels, const BoostOptions& o,
                          const std::function<void(int, const BoostResult&)>& progress, const AfterRound& after_round) {
  const int n = src.samples();
  require(static_cast<int>(labels.size()) == n, "Real AdaBoost: labels and samples differ in number");
  require(o.rounds >= 1 && o.pool >= 1 && o.lut_bins >= 2, "Real AdaBoost: rounds, pool must be >= 1, lut_bins >= 2");
  const double eps = o.epsilon > 0 ? o.epsilon : 0.5 / n;
  std::vector<double> w = initial_weights(labels);
  std::vector<float> values(n);
  std::vector<double> sum(n, 0.0);
  BoostResult result;
  for (int round = 0; round < o.rounds; ++round) {
    const Best best = parallel_search(src, candidate_pool(src.features(), o.pool, o.seed, round), labels, w,
                                      o.lut_bins, o.threads);
    src.values(best.feature, values);
    WeakLut weak{best.feature, lut_from(bin_weights(values, labels, w, o.lut_bins), eps), best.z};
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
