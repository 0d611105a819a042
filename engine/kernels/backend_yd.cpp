// Argument checks of the Y-D plane kernels (seed 002), shared by both backends.
#include <limits>
#include <string>

#include "engine/kernels/backend.h"
#include "engine/kernels/backend_checks.h"
#include "engine/core/error.h"

namespace vkp {

using checks::check_image_shape;
using checks::require_bytes;

namespace {

void check_plane(const YdPlaneShape& plane, const std::string& kernel) {
  try {
    plane.validate();
  } catch (const Error& e) {
    throw Error(kernel + ": " + e.what());
  }
  require(plane.cells() <= std::numeric_limits<uint32_t>::max(), kernel + ": plane cells exceed 2^32");
}

}  // namespace

void Backend::yd_histogram(const Buffer& disparity, const ImageShape& image, const Buffer& row_limits,
                           const YdPlaneShape& plane, Buffer& histogram) {
  require_frame("yd_histogram");
  check_plane(plane, "yd_histogram");
  check_image_shape(image, "yd_histogram");
  require(plane.columns == image.width, "yd_histogram: plane has " + std::to_string(plane.columns) +
                                            " columns but the image is " + std::to_string(image.width) + " wide");
  require_bytes(disparity, disparity_bytes(image.pixels()), "yd_histogram disparity");
  require_bytes(row_limits, static_cast<size_t>(plane.bins) * sizeof(int32_t), "yd_histogram row limits");
  require_bytes(histogram, plane.bytes(), "yd_histogram histogram");
  run_yd_histogram(disparity, image, row_limits, plane, histogram);
}

void Backend::scale_adaptive_filter(const Buffer& histogram, const Buffer& taps, size_t tap_words,
                                    const YdPlaneShape& plane, Buffer& psi, Buffer& psi_hat) {
  require_frame("scale_adaptive_filter");
  check_plane(plane, "scale_adaptive_filter");
  require(tap_words >= static_cast<size_t>(plane.bins) * ScaleAdaptiveTaps::kHeaderWords &&
              tap_words <= std::numeric_limits<uint32_t>::max(),
          "scale_adaptive_filter: the taps table needs at least 4 words per bin (" +
              std::to_string(plane.bins * 4) + "), got " + std::to_string(tap_words));
  require_bytes(histogram, plane.bytes(), "scale_adaptive_filter histogram");
  require_bytes(taps, tap_words * 4, "scale_adaptive_filter taps");
  require_bytes(psi, plane.bytes(), "scale_adaptive_filter psi");
  require_bytes(psi_hat, plane.bytes(), "scale_adaptive_filter psi_hat");
  require(&psi != &psi_hat && &psi != &histogram && &psi_hat != &histogram,
          "scale_adaptive_filter: histogram, psi and psi_hat must be three different buffers");
  run_scale_adaptive_filter(histogram, taps, tap_words, plane, psi, psi_hat);
}

}  // namespace vkp
