// Seed 002's stereo front end up to the filtered Y-D plane: a disparity map and the rig's body
// constraints -> P(y, d) (eq. 8) -> Psi-hat(y, d) (eqs. 9-16), on any Backend, in one frame.
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "engine/kernels/backend.h"
#include "engine/stereo/yd_params.h"
#include "engine/kernels/yd_plane_layout.h"

namespace vkp {

// The filtered plane on the host: psi_hat[b * columns + y] (layout of YdPlaneShape).
struct YdPlane {
  YdPlaneShape shape;
  std::vector<float> psi_hat;
  float at(int bin, int column) const { return psi_hat[static_cast<size_t>(bin) * shape.columns + column]; }
};

// Holds the device buffers and the per-bin tables for one image size, rig and plane, so that a
// sequence uploads only each frame's disparity map.
class YdPlaneBuilder {
 public:
  YdPlaneBuilder(Backend& backend, const ImageShape& image, const YdParams& params, const YdPlaneShape& plane);

  // Records upload + yd_histogram + scale_adaptive_filter in one frame, submits, downloads
  // Psi-hat. disparity: image.pixels() values round(16 d), 0 = none.
  // times, when given, gets the kernels' device times appended.
  YdPlane build(std::span<const uint16_t> disparity, std::vector<KernelTime>* times = nullptr);
  // The same without the download, for benchmarks: returns the kernels' device times.
  std::vector<KernelTime> run(std::span<const uint16_t> disparity);
  // After run()/build(): the unfiltered counts P, for tests and pictures.
  std::vector<uint32_t> download_histogram() const;

  const YdPlaneShape& plane() const { return plane_; }
  const YdParams& params() const { return params_; }

 private:
  Backend& backend_;
  ImageShape image_;
  YdParams params_;
  YdPlaneShape plane_;
  size_t tap_words_ = 0;
  std::unique_ptr<Buffer> disparity_, row_limits_, taps_, histogram_, psi_, psi_hat_;
};

}  // namespace vkp
