// What the rdsf_score kernel reads and writes (engine/kernels/backend.h, rdsf_score;
// shaders/rdsf_score.comp): a window as its cells' pixel edges, the packed model's stride, and a
// window's score. The detector builds windows (engine/rdsf/rdsf_window.h) and packs models
// (engine/rdsf/rdsf_model.h); this header is only the layout both backends agree on.
#pragma once
#include <cstddef>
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


// --- The trainer's exhaustive feature search (train/rdsf/pair_search.h) ---
// Both kernels work on integers so that the CPU and the shader agree bit for bit and the trainer
// picks the same feature on either backend.

// q = sqrt(c_n / Σc) of a rectangle's histogram in fixed point: round(q · kSqrtOne), at most
// kSqrtOne, so S = Σ q_a q_b of two normalised histograms is at most about 2^30.
constexpr uint32_t kSqrtOne = 1u << 15;
constexpr uint32_t kPairSOne = kSqrtOne * kSqrtOne;  // S of two equal histograms

// rdsf_pair_bins: the bin code of every pair of a list for the samples of one block.
//   q      uint16 [rectangles][bins][block_samples]: q of rectangle r, bin n, sample i at
//          (r · bins + n) · block_samples + i (rectangle- then bin-major, samples contiguous)
//   pairs  uint32 per pair: a | b << 16
//   labels uint8 per sample of the block: 1 positive, 0 negative
//   codes  uint8 [pairs][row_bytes]: for pair p and sample i < samples, byte
//          p · row_bytes + first_sample + i = min(S / bin_divisor, lut_bins − 1) + lut_bins · label,
//          S = Σ_n q[a][n][i] · q[b][n][i] (uint32); the bytes from samples up to the next multiple
//          of 4 are written 0; every other byte is left as it was.
struct PairBinsParams {
  int rectangles = 0;
  int bins = 0;           // histogram bins per rectangle
  int block_samples = 0;  // stride of q's sample rows, a multiple of 4
  int samples = 0;        // samples of the block to code, <= block_samples
  int pairs = 0;
  int row_bytes = 0;      // a multiple of 4
  int first_sample = 0;   // a multiple of 4, first_sample + samples <= row_bytes
  int lut_bins = 32;      // K, 2..128 (codes are bytes: 2K <= 256)
};
// S / bin_divisor is ⌊S · K / 2^30⌋ when K is a power of two: the bins of [0, 1] in fixed point.
inline uint32_t pair_bin_divisor(int lut_bins) {
  return (kPairSOne + static_cast<uint32_t>(lut_bins) - 1) / static_cast<uint32_t>(lut_bins);
}
inline size_t pair_q_bytes(const PairBinsParams& p) {
  return static_cast<size_t>(p.rectangles) * p.bins * p.block_samples * sizeof(uint16_t);
}
inline size_t pair_codes_bytes(int pairs, int row_bytes) { return static_cast<size_t>(pairs) * row_bytes; }
// Samples rounded up to whole 32-bit words of codes (and labels): the kernels write 4 at a time.
inline int padded_samples(int samples) { return (samples + 3) / 4 * 4; }

// rdsf_bin_weights: the weighted histogram of every pair's codes (a boosting round's W±_k).
//   codes   as rdsf_pair_bins writes them, [pairs][row_bytes]
//   weights uint32 per sample
//   sums    uint32 [pairs][slots]: sums[p · slots + c] = Σ weights[i] over i < samples with
//           codes[p · row_bytes + i] == c, modulo 2^32 (exact, in any order, when Σ weights < 2^32);
//           codes >= slots count nowhere
struct BinWeightsParams {
  int pairs = 0;
  int samples = 0;
  int row_bytes = 0;  // a multiple of 4, >= samples
  int slots = 64;     // 2 · lut_bins, 1..256
};

}  // namespace vkp::rdsf
