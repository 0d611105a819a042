// How seed 000's kernels hold their data (METHODS.md A.3-A.5): the two edge-gradient planes, the
// integral images the windows are summed from, the windows, the packed pose templates and asc
// codebook, and what the scoring kernel writes per window. Both backends read the same packed
// tables, so integer results agree bit for bit and R differs only by float rounding.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/kernels/image_layout.h"

namespace vkp {

// The accumulated gradient features: a window's gradient summed per column into kTemplateColumns
// bins (horizontal feature) and per row into kTemplateRows bins (vertical feature).
constexpr int kTemplateColumns = 16;
constexpr int kTemplateRows = 32;
constexpr int kTemplateFeatureLength = kTemplateColumns + kTemplateRows;
constexpr int kMaxTemplates = 4;
// An asc descriptor is the 3x3 binary cells of the foreground mask around a keypoint: a 9-bit
// code, bit 3 i + j for the cell in row i, column j (top left = bit 0).
constexpr int kAscCodes = 512;
constexpr int kAscSetWords = kAscCodes / 32;
constexpr int kMaxCodebook = 32;

// Edge-gradient planes: one uint16 per pixel, packed two per word (disparity_bytes).
inline size_t edge_plane_bytes(size_t pixels) { return disparity_bytes(pixels); }

// Integral image of a plane: (width + 1) x (height + 1) uint32, entry (y, x) = the sum of the
// plane over rows < y and columns < x; row 0 and column 0 are zero.
inline size_t integral_image_bytes(const ImageShape& s) {
  return static_cast<size_t>(s.width + 1) * static_cast<size_t>(s.height + 1) * 4;
}

enum class IntegralInput : uint32_t { Gray8 = 8, Plane16 = 16 };

struct IntegralImageParams {
  ImageShape image;
  IntegralInput input = IntegralInput::Plane16;  // gray_bytes (8-bit) or edge_plane_bytes (16-bit)
};

// A window in pixels, inside the image (x, y >= 0, x + w <= width, y + h <= height, w, h >= 1).
struct TemplateWindow {
  int32_t x = 0, y = 0, w = 0, h = 0;
};
static_assert(sizeof(TemplateWindow) == 16);

// What template_scores writes for each window.
struct TemplateScore {
  float best = 0;           // max over the templates of R = (R_H + R_V) / 2, in [-1, 1]
  uint32_t pose = 0;        // the template that gave it
  uint32_t asc_kinds = 0;   // codebook kinds found among the window's asc descriptors (0 unless computed)
  uint32_t keypoints = 0;   // descriptors taken (0 unless computed)
};
static_assert(sizeof(TemplateScore) == 16);

struct TemplateScoreParams {
  ImageShape image;
  int windows = 0;
  int templates = 0;  // 1..kMaxTemplates
  // The asc descriptors are taken only where asc_low < best <= asc_high (the cascade's band).
  float asc_low = 0, asc_high = 0;
  // A keypoint: a pixel of the window's upper asc_upper_percent of rows, on the asc_step grid,
  // whose horizontal-edge magnitude (the vertical gradient) is at least asc_edge.
  int asc_upper_percent = 50;
  int asc_step = 2;
  int asc_edge = 24;
  // Throws Error naming the field out of range.
  void validate() const;
};

// The cell side of a window's asc descriptors: an eighth of its width, at least one pixel.
inline int asc_cell_side(int window_width) { return window_width / 8 > 1 ? window_width / 8 : 1; }

// The kernel's template table: per template kTemplateFeatureLength floats, the horizontal then
// the vertical feature, each centred on its mean and scaled to unit norm (a flat feature is all 0).
std::vector<float> pack_templates(std::span<const std::array<float, kTemplateFeatureLength>> features);

// The codebook as the kernel reads it: kAscSetWords words of the set of its codes (bit c % 32 of
// word c / 32), then their count. Codes must be distinct 9-bit codes, at most kMaxCodebook.
constexpr size_t kCodebookWords = kAscSetWords + 1;
std::array<uint32_t, kCodebookWords> pack_codebook(std::span<const uint16_t> codes);

// The [0, 1] normalisation and the bin means of one feature: bins[k] = the mean of a span split
// into n bins by integer division (bin k covers [start + k len / n, start + (k+1) len / n), at
// least one element). Shared by the trainer and the CPU reference.
inline int template_bin_begin(int start, int length, int bins, int k) { return start + k * length / bins; }
inline int template_bin_end(int start, int length, int bins, int k) {
  const int e = start + (k + 1) * length / bins;
  const int b = template_bin_begin(start, length, bins, k);
  return e > b ? e : b + 1;
}

}  // namespace vkp
