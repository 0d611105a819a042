// The background-model kernels' data: the per-pixel state, the fixed-point parameters and the
// label values, shared by the engine (BackgroundModel), the CPU reference and the shaders.
//
// Everything is integer fixed point so that both backends produce the same state and the same
// masks bit for bit (docs/methods/background_subtraction.md has the equations):
//   mean  Q8 grey levels        (value * 256; 0 .. 65280)
//   var   Q8 grey levels^2      (variance * 256), kept in [var_min, var_max]
//   alpha Q12 learning rates    (rate * 4096; <= 2048)
#pragma once
#include <cstddef>
#include <cstdint>

#include "engine/kernels/image_layout.h"

namespace vkp {

// Label bytes that background_classify writes (the same shadow value as OpenCV's MOG2).
constexpr uint8_t kLabelBackground = 0;
constexpr uint8_t kLabelShadow = 127;
constexpr uint8_t kLabelForeground = 255;

// The state buffer holds, per pixel and channel (channel fastest), two uint32: mean, var.
constexpr size_t kBackgroundStateWords = 2;
inline size_t background_state_bytes(size_t pixels, int channels) {
  return pixels * static_cast<size_t>(channels) * kBackgroundStateWords * sizeof(uint32_t);
}
// Image bytes: `channels` interleaved bytes per pixel (grey, or BGR as OpenCV holds colour),
// padded to a whole word like gray_bytes.
inline size_t background_image_bytes(size_t pixels, int channels) {
  return gray_bytes(pixels * static_cast<size_t>(channels));
}

struct BackgroundKernelParams {
  ImageShape shape;
  int channels = 1;               // 1 (grey) or 3 (colour)
  // Classification: foreground where d^2 > max(k^2 var, floor^2) in any channel, d = x - mean.
  uint32_t k2_q8 = 0;             // k^2 * 256
  uint32_t floor2_q8 = 0;         // floor^2 * 256 (grey levels^2)
  // Shadow: every brightness ratio x/mean in [lo, hi] and their spread (max - min) <= spread;
  // the ratios are of the 3x3 neighbourhood for grey input (local texture kept) and of the
  // channels for colour input (chromaticity kept). Backgrounds darker than min_mean never hold
  // shadows (the ratio is meaningless there).
  uint32_t shadow_lo_q8 = 0;      // ratio * 256
  uint32_t shadow_hi_q8 = 0;
  uint32_t shadow_spread_q8 = 0;
  uint32_t shadow_min_mean_q8 = 0;  // grey level * 256
  // Update: mean += alpha (x - mean), var += alpha (min(d^2, var_max) - var), clamped.
  uint32_t alpha_bg_q12 = 0;      // where the label is background
  uint32_t alpha_fg_q12 = 0;      // where it is shadow or foreground (selective update)
  uint32_t var_min_q8 = 0;
  uint32_t var_max_q8 = 0;
};

enum class MorphologyOp : uint32_t { kErode = 0, kDilate = 1 };
enum class MorphologyAxis : uint32_t { kRows = 0, kColumns = 1 };

// One pass of a binary mask operation: a pixel is set where its byte is kLabelForeground; the
// output is kLabelForeground or 0. The window is 2 radius + 1 pixels along `axis` (kRows: along
// each row, x +- radius), clipped to the image. A pass along the rows followed by one along the
// columns is the square (2 radius + 1)^2 operation exactly, clipping included (the clipped square
// is the product of the two clipped intervals), at 2(2r+1) reads per pixel instead of (2r+1)^2.
struct MorphologyParams {
  ImageShape shape;
  MorphologyOp op = MorphologyOp::kErode;
  int radius = 1;                 // 1..7
  MorphologyAxis axis = MorphologyAxis::kRows;
};

// Speck removal: a foreground pixel stays foreground (kLabelForeground) only when at least
// min_neighbours of its 8 neighbours inside the image are foreground too; everything else
// becomes 0. Isolated noise pixels go, while a 1-pixel-wide line (2 neighbours) stays, which an
// opening would erase.
struct DespeckleParams {
  ImageShape shape;
  int min_neighbours = 2;         // 1..8
};

}  // namespace vkp
