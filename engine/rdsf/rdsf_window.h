// A detection window as the rdsf_score kernel reads it: the pixel edges of its 8 x 16 cells and
// which depth bins lie wholly in front of it (occluders, seed 001 eq. 9). Edges are rounded on
// the host once, so both backends see identical integer rectangles.
#pragma once
#include <cstdint>

#include <vkpeople/geometry.hpp>
#include "engine/rdsf/rdsf_model.h"
#include "engine/rdsf/rdsf_rectangles.h"

namespace vkp::rdsf {

struct WindowCells {
  int32_t col[kCellsX + 1];   // pixel x of each cell column edge
  int32_t row[kCellsY + 1];   // pixel y of each cell row edge
  uint32_t occluding_bins;    // bins [0, occluding_bins) are closer than depth - margin
  uint32_t bin_range;         // the histogram's bins [first, end): first | end << 16 (Model::relative_bins)
};
inline uint32_t first_bin(const WindowCells& w) { return w.bin_range & 0xffffu; }
inline uint32_t end_bin(const WindowCells& w) { return w.bin_range >> 16; }
static_assert(sizeof(WindowCells) == 28 * 4, "shaders/rdsf_score.comp reads 28 words per window");

// The part of `box` the model classifies (its top window_top_fraction), cut into cells.
WindowCells window_cells(const ImageBox& box, float depth_m, const Model& model);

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
