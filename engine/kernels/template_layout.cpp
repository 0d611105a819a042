#include "engine/kernels/template_layout.h"

#include <cmath>
#include <string>

#include "engine/core/error.h"

namespace vkp {

void TemplateScoreParams::validate() const {
  require(windows >= 0, "template_scores: windows must be >= 0, got " + std::to_string(windows));
  require(templates >= 1 && templates <= kMaxTemplates, "template_scores: templates must be 1.." +
                                                            std::to_string(kMaxTemplates) + ", got " +
                                                            std::to_string(templates));
  require(!std::isnan(asc_low) && !std::isnan(asc_high), "template_scores: the asc band must not be NaN");
  require(asc_upper_percent >= 1 && asc_upper_percent <= 100,
          "template_scores: asc_upper_percent must be 1..100, got " + std::to_string(asc_upper_percent));
  require(asc_step >= 1 && asc_step <= 16, "template_scores: asc_step must be 1..16, got " + std::to_string(asc_step));
  require(asc_edge >= 0 && asc_edge <= 65535, "template_scores: asc_edge must be 0..65535, got " +
                                                  std::to_string(asc_edge));
}

namespace {

// Centres v[begin, end) on its mean and scales it to unit norm; all 0 when it is flat.
void centre_and_scale(std::span<float> v) {
  double mean = 0;
  for (float x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double norm = 0;
  for (float x : v) norm += (x - mean) * (x - mean);
  norm = std::sqrt(norm);
  for (float& x : v) x = norm > 1e-12 ? static_cast<float>((x - mean) / norm) : 0.0f;
}

}  // namespace

std::vector<float> pack_templates(std::span<const std::array<float, kTemplateFeatureLength>> features) {
  require(!features.empty() && features.size() <= static_cast<size_t>(kMaxTemplates),
          "template table: 1.." + std::to_string(kMaxTemplates) + " templates, got " + std::to_string(features.size()));
  std::vector<float> out;
  out.reserve(features.size() * kTemplateFeatureLength);
  for (const auto& f : features) {
    std::vector<float> t(f.begin(), f.end());
    centre_and_scale(std::span<float>(t).first(kTemplateColumns));
    centre_and_scale(std::span<float>(t).subspan(kTemplateColumns));
    out.insert(out.end(), t.begin(), t.end());
  }
  return out;
}

std::array<uint32_t, kCodebookWords> pack_codebook(std::span<const uint16_t> codes) {
  require(codes.size() <= static_cast<size_t>(kMaxCodebook),
          "asc codebook: at most " + std::to_string(kMaxCodebook) + " codes, got " + std::to_string(codes.size()));
  std::array<uint32_t, kCodebookWords> out{};
  for (size_t k = 0; k < codes.size(); ++k) {
    require(codes[k] < kAscCodes, "asc codebook: code " + std::to_string(codes[k]) + " is not a 9-bit code");
    uint32_t& word = out[codes[k] / 32];
    const uint32_t bit = 1u << (codes[k] % 32);
    require((word & bit) == 0, "asc codebook: code " + std::to_string(codes[k]) + " is listed twice");
    word |= bit;
  }
  out[kAscSetWords] = static_cast<uint32_t>(codes.size());
  return out;
}

}  // namespace vkp
