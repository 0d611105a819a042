// Seed 000's window classifier features, every window at once (METHODS.md A.3-A.5):
//   R: the window's vertical-edge gradient summed per column into kTemplateColumns bins and per
//      row into kTemplateRows bins (bin means, from the gradient's integral image), each feature
//      normalised to [0, 1], and R = (R_NCC,H + R_NCC,V) / 2 against each pose template (zero-mean
//      normalised cross-correlation); best = the largest R, pose = its template.
//   asc: only where asc_low < best <= asc_high: at every keypoint (engine/kernels/template_layout.h)
//      the 3x3 cells of side asc_cell_side(w) centred on it, each 1 when at least half of its
//      pixels inside the image are foreground; the window's set of these 9-bit codes, and
//      asc_kinds = how many of the codebook's codes are in it.
// The float steps are written once here and followed by shaders/template_scores.comp in the same
// order; R agrees within 1e-5 between the backends, asc_kinds and keypoints exactly.
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "engine/kernels/template_layout.h"
#include "kernels_cpu/thread_pool.h"

namespace vkp::cpu {

struct TemplateInputs {
  std::span<const uint32_t> gradient_integral;  // integral image of the vertical-edge plane
  std::span<const uint32_t> mask_integral;      // integral image of the foreground (0/1 per pixel)
  std::span<const uint16_t> horizontal;         // the horizontal-edge plane
  std::span<const TemplateWindow> windows;
  std::span<const float> templates;             // pack_templates
  std::span<const uint32_t> codebook;           // pack_codebook
};

// The window's two features as raw bin means (before the [0, 1] normalisation): what the
// trainer averages into the templates.
std::array<float, kTemplateFeatureLength> accumulated_features(std::span<const uint32_t> gradient_integral, int width,
                                                               const TemplateWindow& window);

// The window's set of asc codes (bit c % 32 of word c / 32) and, in *keypoints, how many
// keypoints gave them: what the trainer builds the codebook from.
std::array<uint32_t, kAscSetWords> asc_code_set(const TemplateInputs& in, const TemplateScoreParams& p,
                                                const TemplateWindow& window, uint32_t* keypoints);

void template_scores(const TemplateInputs& in, const TemplateScoreParams& p, std::span<TemplateScore> out,
                     ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
