// Argument checks of the background-model kernels (engine/kernels/backend.h, "background model and
// foreground masks"): both backends reject the same bad calls with the same message.
#include <limits>
#include <string>

#include "engine/kernels/backend.h"
#include "engine/kernels/backend_checks.h"
#include "engine/core/error.h"

namespace vkp {

using checks::check_image_shape;
using checks::require_bytes;

namespace {

void check_params(const BackgroundKernelParams& p, const std::string& kernel) {
  check_image_shape(p.shape, kernel);
  require(p.channels == 1 || p.channels == 3, kernel + ": channels must be 1 or 3, got " + std::to_string(p.channels));
  // Every product of the fixed-point arithmetic must fit its 32-bit word (background_kernels.h).
  require(p.var_min_q8 >= 1 && p.var_min_q8 <= p.var_max_q8 && p.var_max_q8 <= (1u << 19),
          kernel + ": variance bounds must satisfy 1 <= var_min <= var_max <= 2^19 (Q8 grey levels^2)");
  require(static_cast<uint64_t>(p.k2_q8) * p.var_max_q8 <= std::numeric_limits<uint32_t>::max(),
          kernel + ": k^2 * var_max overflows 32 bits (k too large for the variance bound)");
  require(p.floor2_q8 <= (1u << 24), kernel + ": floor^2 beyond 2^24 (Q8)");
  require(p.shadow_min_mean_q8 >= 256, kernel + ": shadow_min_mean must be at least one grey level (256 in Q8)");
  require(p.shadow_lo_q8 <= p.shadow_hi_q8, kernel + ": shadow ratio bounds reversed");
  require(p.alpha_bg_q12 <= 2048 && p.alpha_fg_q12 <= 2048, kernel + ": learning rates must be in [0, 0.5]");
}

}  // namespace

void Backend::background_classify(const Buffer& image, const Buffer& state, const BackgroundKernelParams& p,
                                  Buffer& labels) {
  require_frame("background_classify");
  check_params(p, "background_classify");
  const size_t n = p.shape.pixels();
  require_bytes(image, background_image_bytes(n, p.channels), "background_classify image");
  require_bytes(state, background_state_bytes(n, p.channels), "background_classify state");
  require_bytes(labels, gray_bytes(n), "background_classify labels");
  run_background_classify(image, state, p, labels);
}

void Backend::background_update(const Buffer& image, const Buffer& labels, const BackgroundKernelParams& p,
                                Buffer& state) {
  require_frame("background_update");
  check_params(p, "background_update");
  const size_t n = p.shape.pixels();
  require_bytes(image, background_image_bytes(n, p.channels), "background_update image");
  require_bytes(labels, gray_bytes(n), "background_update labels");
  require_bytes(state, background_state_bytes(n, p.channels), "background_update state");
  run_background_update(image, labels, p, state);
}

void Backend::mask_morphology(const Buffer& src, const MorphologyParams& p, Buffer& dst) {
  require_frame("mask_morphology");
  check_image_shape(p.shape, "mask_morphology");
  require(p.op == MorphologyOp::kErode || p.op == MorphologyOp::kDilate, "mask_morphology: unknown operation");
  require(p.axis == MorphologyAxis::kRows || p.axis == MorphologyAxis::kColumns, "mask_morphology: unknown axis");
  require(p.radius >= 1 && p.radius <= 7, "mask_morphology: radius must be 1..7, got " + std::to_string(p.radius));
  require(&src != &dst, "mask_morphology: source and destination must be different buffers");
  const size_t bytes = gray_bytes(p.shape.pixels());
  require_bytes(src, bytes, "mask_morphology source");
  require_bytes(dst, bytes, "mask_morphology destination");
  run_mask_morphology(src, p, dst);
}

void Backend::mask_despeckle(const Buffer& src, const DespeckleParams& p, Buffer& dst) {
  require_frame("mask_despeckle");
  check_image_shape(p.shape, "mask_despeckle");
  require(p.min_neighbours >= 1 && p.min_neighbours <= 8,
          "mask_despeckle: min_neighbours must be 1..8, got " + std::to_string(p.min_neighbours));
  require(&src != &dst, "mask_despeckle: source and destination must be different buffers");
  const size_t bytes = gray_bytes(p.shape.pixels());
  require_bytes(src, bytes, "mask_despeckle source");
  require_bytes(dst, bytes, "mask_despeckle destination");
  run_mask_despeckle(src, p, dst);
}

}  // namespace vkp
