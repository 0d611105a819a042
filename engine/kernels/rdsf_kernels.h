// What the rdsf_score kernel reads and writes (engine/kernels/backend.h, rdsf_score;
// shaders/rdsf_score.comp): a window as its cells' pixel edges, the packed model's stride, and a
// window's score. The detector builds windows (engine/rdsf/rdsf_window.h) and packs models
// (engine/rdsf/rdsf_model.h); this header is only the layout both backends agree on.
#pragma once
#include <cstdint>

namespace vkp::rdsf {

constexpr int kCellsX = 8;  // seed 001: 64x128 px window = 8x16 cells of 8x8 px
constexpr int kCellsY = 16;

// A detection window: the pixel edges of its kCellsX x kCellsY cells and which depth bins lie
// wholly in front of it (occluders, seed 001 eq. 9). Edges are rounded on the host once, so both
// backends see identical integer rectangles.
struct WindowCells {
  int32_t col[kCellsX + 1];   // pixel x of each cell column edge
  int32_t row[kCellsY + 1];   // pixel y of each cell row edge
  uint32_t occluding_bins;    // bins [0, occluding_bins) are closer than depth - margin
  uint32_t bin_range;         // the histogram's bins [first, end): first | end << 16 (Model::relative_bins)
};
inline uint32_t first_bin(const WindowCells& w) { return w.bin_range & 0xffffu; }
inline uint32_t end_bin(const WindowCells& w) { return w.bin_range >> 16; }
static_assert(sizeof(WindowCells) == 28 * 4, "shaders/rdsf_score.comp reads 28 words per window");

// Words per weak classifier in the packed model (pack_weak_classifiers): rect_a, rect_b,
// reject_below, then the look-up table.
inline int packed_stride(int lut_bins) { return 3 + lut_bins; }

// What the rdsf_score kernel needs besides its buffers.
struct ScoreParams {
  int windows = 0;
  int weak = 0;           // weak classifiers in the packed model (pack_weak_classifiers)
  int lut_bins = 32;
  bool occlusion = true;  // seed 001 eq. 11 (weights 1 - OR_t) vs eq. 6 (plain sum)
};

// Per window: the (occlusion-weighted) sum of the weak classifiers evaluated, how many were
// evaluated before the soft cascade stopped it, and whether it was rejected.
struct WindowScore {
  float score;
  uint32_t evaluated;
  uint32_t rejected;
  uint32_t reserved;
};
static_assert(sizeof(WindowScore) == 16, "shaders/rdsf_score.comp writes 4 words per window");

}  // namespace vkp::rdsf
