#include "train/rdsf/pair_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/error.h"
#include "engine/rdsf/rdsf_rectangles.h"

namespace vkp::rdsf {

namespace {

// q of samples [first, first + count) in the kernel's layout, [rectangle][bin][block_samples].
std::vector<uint16_t> quantized_block(const SqrtHistograms& q, int first, int count, int block_samples) {
  const int bins = q.bins;
  std::vector<uint16_t> out(q.rectangles.size() * bins * static_cast<size_t>(block_samples), 0);
  for (size_t r = 0; r < q.rectangles.size(); ++r) {
    uint16_t* rect = out.data() + r * bins * block_samples;
    const float* src = q.rectangles[r].data() + static_cast<size_t>(first) * bins;
    for (int i = 0; i < count; ++i)
      for (int n = 0; n < bins; ++n) {
        const float v = std::clamp(src[static_cast<size_t>(i) * bins + n], 0.0f, 1.0f);
        rect[static_cast<size_t>(n) * block_samples + i] = static_cast<uint16_t>(v * kSqrtOne + 0.5f);
      }
  }
  return out;
}

}  // namespace

std::vector<uint32_t> fixed_point_weights(std::span<const double> weights) {
  double total = 0.0;
  for (double w : weights) total += w;
  require(total > 0.0, "PairSearch: the round's weights sum to zero");
  std::vector<uint32_t> out(weights.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = static_cast<uint32_t>(std::llround(weights[i] / total * kWeightOne));
  return out;
}

double fixed_point_z(std::span<const uint32_t> sums) {
  const size_t k = sums.size() / 2;
  double z = 0.0;
  for (size_t b = 0; b < k; ++b) z += std::sqrt(static_cast<double>(sums[b]) * static_cast<double>(sums[k + b]));
  return 2.0 * z / kWeightOne;
}

std::vector<std::pair<int, int>> all_rectangle_pairs() {
  std::vector<std::pair<int, int>> out(kPairs);
  for (int p = 0; p < kPairs; ++p) out[p] = pair_of(p);
  return out;
}

PairSearch::PairSearch(Backend& backend, const SqrtHistograms& q, std::span<const int8_t> labels,
                       const std::vector<std::pair<int, int>>& pairs, int lut_bins, size_t buffer_bytes)
    : backend_(backend),
      features_(static_cast<int>(pairs.size())),
      samples_(q.samples),
      row_bytes_(padded_samples(std::max(q.samples, 1))),
      lut_bins_(lut_bins) {
  const int rectangles = static_cast<int>(q.rectangles.size());
  require(static_cast<int>(labels.size()) == q.samples, "PairSearch: labels and samples differ in number");
  require(q.samples >= 1 && q.bins >= 1 && rectangles >= 1 && features_ >= 1,
          "PairSearch: needs samples, bins, rectangles and pairs");
  require(lut_bins >= 2 && lut_bins <= 128, "PairSearch: lut_bins must be in 2..128");
  for (const auto& r : q.rectangles)
    require(r.size() >= static_cast<size_t>(q.samples) * q.bins, "PairSearch: a rectangle holds too few values");
  require(static_cast<size_t>(row_bytes_) <= buffer_bytes, "PairSearch: too many samples for one codes row");
  const int per_chunk = static_cast<int>(std::min<size_t>(
      {buffer_bytes / row_bytes_, buffer_bytes / (2 * lut_bins * sizeof(uint32_t)), static_cast<size_t>(features_)}));
  require(per_chunk >= 1, "PairSearch: buffer_bytes too small for one pair's sums");
  for (int first = 0; first < features_; first += per_chunk) {
    Chunk c;
    c.first = first;
    c.count = std::min(per_chunk, features_ - first);
    std::vector<uint32_t> ids(c.count);
    for (int j = 0; j < c.count; ++j) {
      const auto [a, b] = pairs[first + j];
      require(a >= 0 && b >= 0 && a < rectangles && b < rectangles, "PairSearch: a pair names a missing rectangle");
      ids[j] = static_cast<uint32_t>(a) | static_cast<uint32_t>(b) << 16;
    }
    c.pairs = backend.create_buffer(ids.size() * sizeof(uint32_t));
    backend.upload(*c.pairs, ids.data(), ids.size() * sizeof(uint32_t));
    c.codes = backend.create_buffer(pair_codes_bytes(c.count, row_bytes_));
    c.sums = backend.create_buffer(static_cast<size_t>(c.count) * 2 * lut_bins * sizeof(uint32_t));
    chunks_.push_back(std::move(c));
  }
  weights_ = backend.create_buffer(static_cast<size_t>(q.samples) * sizeof(uint32_t));
  code_pairs(q, labels, rectangles, buffer_bytes);
}

// The table goes to the device a block of samples at a time (a q block within buffer_bytes),
// each block coding its columns of every chunk's codes.
void PairSearch::code_pairs(const SqrtHistograms& q, std::span<const int8_t> labels, int rectangles,
                            size_t buffer_bytes) {
  const size_t per_sample = static_cast<size_t>(rectangles) * q.bins * sizeof(uint16_t);
  const int max_block = static_cast<int>(std::min<size_t>(buffer_bytes / per_sample, row_bytes_)) / 4 * 4;
  require(max_block >= 4, "PairSearch: too many rectangles and bins for one q block");
  const int block = max_block;
  const auto q_buffer = backend_.create_buffer(per_sample * block);
  const auto label_buffer = backend_.create_buffer(block);
  for (int first = 0; first < samples_; first += block) {
    const int count = std::min(block, samples_ - first);
    const std::vector<uint16_t> qb = quantized_block(q, first, count, block);
    std::vector<uint8_t> lb(block, 0);
    for (int i = 0; i < count; ++i) lb[i] = labels[first + i] > 0 ? 1 : 0;
    backend_.upload(*q_buffer, qb.data(), qb.size() * sizeof(uint16_t));
    backend_.upload(*label_buffer, lb.data(), lb.size());
    Frame f = backend_.begin_frame();
    for (Chunk& c : chunks_) {
      const PairBinsParams p{rectangles, q.bins, block, count, c.count, row_bytes_, first, lut_bins_};
      backend_.rdsf_pair_bins(*q_buffer, *c.pairs, *label_buffer, *c.codes, p);
    }
    f.submit();
  }
}

std::vector<uint32_t> PairSearch::bin_sums(std::span<const uint32_t> weights) {
  require(static_cast<int>(weights.size()) == samples_, "PairSearch::bin_sums: one weight per sample");
  const int slots = 2 * lut_bins_;
  backend_.upload(*weights_, weights.data(), weights.size() * sizeof(uint32_t));
  Frame f = backend_.begin_frame();
  for (Chunk& c : chunks_)
    backend_.rdsf_bin_weights(*c.codes, *weights_, *c.sums, {c.count, samples_, row_bytes_, slots});
  f.submit();
  std::vector<uint32_t> out(static_cast<size_t>(features_) * slots);
  for (const Chunk& c : chunks_)
    backend_.download(*c.sums, out.data() + static_cast<size_t>(c.first) * slots,
                      static_cast<size_t>(c.count) * slots * sizeof(uint32_t));
  return out;
}

FeatureSearch::Found PairSearch::best(std::span<const double> weights) {
  const std::vector<uint32_t> sums = bin_sums(fixed_point_weights(weights));
  const size_t slots = 2 * static_cast<size_t>(lut_bins_);
  Found best{-1, std::numeric_limits<double>::infinity()};
  for (int f = 0; f < features_; ++f) {
    const double z = fixed_point_z(std::span<const uint32_t>(sums).subspan(f * slots, slots));
    if (z < best.z) best = {f, z};  // strictly smaller: a tie keeps the lower index
  }
  return best;
}

}  // namespace vkp::rdsf
