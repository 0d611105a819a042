#include "engine/background/background_params.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/error.h"

namespace vkp {

namespace {

void require_in(double v, double lo, double hi, const char* name) {
  require(std::isfinite(v) && v >= lo && v <= hi, std::string("background model: ") + name + " must be in [" +
                                                      std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                                      std::to_string(v));
}

uint32_t q(double v, double scale) { return static_cast<uint32_t>(std::lround(v * scale)); }

}  // namespace

BackgroundKernelParams kernel_params(const BackgroundParams& p, ImageShape shape, int channels) {
  require_in(p.learning_rate, 0, 0.5, "learning_rate");
  require_in(p.foreground_rate, 0, 0.5, "foreground_rate");
  require_in(p.max_sigma, 1, 40, "max_sigma");
  require_in(p.min_sigma, 0.1, p.max_sigma, "min_sigma");
  require_in(p.initial_sigma, p.min_sigma, p.max_sigma, "initial_sigma");
  require_in(p.k_sigma, 0.5, 6, "k_sigma");
  require_in(p.floor, 0, 255, "floor");
  require_in(p.shadow_lo, 0, 1, "shadow_lo");
  require_in(p.shadow_hi, p.shadow_lo, 1, "shadow_hi");
  require_in(p.shadow_spread, 0, 1, "shadow_spread");
  require_in(p.shadow_min_mean, 1, 255, "shadow_min_mean");
  require(p.open_radius >= 0 && p.open_radius <= 7, "background model: open_radius must be 0..7");
  require(p.close_radius >= 0 && p.close_radius <= 7, "background model: close_radius must be 0..7");
  require(p.min_blob_area >= 0, "background model: min_blob_area must not be negative");
  require(p.despeckle_neighbours >= 0 && p.despeckle_neighbours <= 8,
          "background model: despeckle_neighbours must be 0..8");
  BackgroundKernelParams k;
  k.shape = shape;
  k.channels = channels;
  k.k2_q8 = q(p.k_sigma * p.k_sigma, 256);
  k.floor2_q8 = q(p.floor * p.floor, 256);
  k.shadow_lo_q8 = q(p.shadow_lo, 256);
  k.shadow_hi_q8 = q(p.shadow_hi, 256);
  k.shadow_spread_q8 = q(p.shadow_spread, 256);
  k.shadow_min_mean_q8 = q(p.shadow_min_mean, 256);
  k.alpha_bg_q12 = q(p.learning_rate, 4096);
  k.alpha_fg_q12 = q(p.foreground_rate, 4096);
  k.var_min_q8 = std::max(1u, q(p.min_sigma * p.min_sigma, 256));
  k.var_max_q8 = q(p.max_sigma * p.max_sigma, 256);
  return k;
}

}  // namespace vkp
