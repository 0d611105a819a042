// The background model's parameters in natural units, and their fixed-point form for the
// kernels (BackgroundKernelParams). Defaults and why: docs/methods/background_subtraction.md.
#pragma once
#include "engine/kernels/background_kernels.h"

namespace vkp {

struct BackgroundParams {
  // Running statistics.
  double learning_rate = 0.02;        // alpha where the pixel is background (~50 frames memory)
  double foreground_rate = 0.002;     // alpha where it is shadow or foreground: people do not
                                      // melt into the background, a moved chair still does
  double initial_sigma = 4.0;         // grey levels: the spread assumed for a background image
  double min_sigma = 2.0;             // the simulator's (and a good sensor's) pixel noise
  double max_sigma = 40.0;            // bounds the fixed-point products (background_kernels.h)
  // Threshold: |x - mean| > max(k sigma, floor).
  double k_sigma = 3.0;
  double floor = 12.0;                // grey levels: below this a change is noise or lighting
  // Shadows: darker by a ratio in [lo, hi] with the texture (grey) or chromaticity (colour) kept.
  double shadow_lo = 0.40;
  double shadow_hi = 0.90;
  double shadow_spread = 0.15;        // max - min of the ratios (pixel noise alone spreads 9
                                      // ratios by ~0.12 over a background of 50 grey levels)
  double shadow_min_mean = 24.0;      // grey levels: darker backgrounds never count as shadowed
  // Mask cleaning, in this order: despeckle, opening, closing, small blobs.
  int despeckle_neighbours = 3;       // 0 = off; else a foreground pixel needs this many of its
                                      // 8 neighbours: specks and 1-px lines go, 2-px limbs stay
  int open_radius = 0;                // erode then dilate (off: it erases thin limbs of far people)
  int close_radius = 1;               // dilate then erode: fills holes narrower than 3 px
  int min_blob_area = 120;            // pixels (8-connected) of the smallest kept blob
};

// Checks the ranges (one-line Error naming the parameter) and converts to fixed point.
BackgroundKernelParams kernel_params(const BackgroundParams& p, ImageShape shape, int channels);

}  // namespace vkp
