#include "engine/stereo/yd_plane.h"

#include <string>

#include "engine/core/error.h"

namespace vkp {

YdPlaneBuilder::YdPlaneBuilder(Backend& backend, const ImageShape& image, const YdParams& params,
                               const YdPlaneShape& plane)
    : backend_(backend), image_(image), params_(params), plane_(plane) {
  require(image.width > 0 && image.height > 0, "Y-D plane: empty image");
  require(plane.columns == image.width, "Y-D plane: plane columns must equal the image width");
  require(params.image_height == image.height,
          "Y-D plane: rig parameters are for " + std::to_string(params.image_height) + " rows, the image has " +
              std::to_string(image.height));
  const std::vector<int32_t> limits = yd_row_limits(params, plane);
  const ScaleAdaptiveTaps taps = scale_adaptive_taps(params, plane);
  tap_words_ = taps.words.size();
  disparity_ = backend.create_buffer(disparity_bytes(image.pixels()));
  row_limits_ = backend.create_buffer(limits.size() * sizeof(int32_t));
  taps_ = backend.create_buffer(tap_words_ * sizeof(uint32_t));
  histogram_ = backend.create_buffer(plane.bytes());
  psi_ = backend.create_buffer(plane.bytes());
  psi_hat_ = backend.create_buffer(plane.bytes());
  backend.upload(*row_limits_, limits.data(), limits.size() * sizeof(int32_t));
  backend.upload(*taps_, taps.words.data(), tap_words_ * sizeof(uint32_t));
}

std::vector<KernelTime> YdPlaneBuilder::run(std::span<const uint16_t> disparity) {
  require(disparity.size() == image_.pixels(), "Y-D plane: disparity map has " + std::to_string(disparity.size()) +
                                                    " pixels, expected " + std::to_string(image_.pixels()));
  // The buffer is padded to a whole word; the pad value is never read as a pixel.
  backend_.upload(*disparity_, disparity.data(), disparity.size() * sizeof(uint16_t));
  Frame recording = backend_.begin_frame();
  backend_.yd_histogram(*disparity_, image_, *row_limits_, plane_, *histogram_);
  backend_.scale_adaptive_filter(*histogram_, *taps_, tap_words_, plane_, *psi_, *psi_hat_);
  return recording.submit();
}

YdPlane YdPlaneBuilder::build(std::span<const uint16_t> disparity, std::vector<KernelTime>* times) {
  std::vector<KernelTime> t = run(disparity);
  if (times != nullptr) times->insert(times->end(), t.begin(), t.end());
  YdPlane out{plane_, std::vector<float>(plane_.cells())};
  backend_.download(*psi_hat_, out.psi_hat.data(), plane_.bytes());
  return out;
}

std::vector<uint32_t> YdPlaneBuilder::download_histogram() const {
  std::vector<uint32_t> p(plane_.cells());
  backend_.download(*histogram_, p.data(), plane_.bytes());
  return p;
}

}  // namespace vkp
