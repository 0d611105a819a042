// Semi-global matching of a rectified 8-bit pair (Hirschmüller 2008) on any Backend: census
// codes, Hamming costs, 4 or 8 path aggregation, winner takes all with a uniqueness test and an
// integer sub-pixel parabola, and a left-right check. docs/methods/stereo_sgm.md
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "engine/kernels/backend.h"
#include "engine/stereo/stereo_image.h"

namespace vkp {

// Defaults: the same for every scene (only the disparity range changes); chosen and measured in
// docs/methods/stereo_sgm.md.
struct SgmParams {
  int disparities = 64;  // d = 0 .. disparities-1; a multiple of 4
  int p1 = 30;           // penalty of a 1-px disparity step between path neighbours (census costs 0..62)
  int p2 = 100;          // penalty of a larger jump
  int paths = 8;         // 4 or 8
  // Off by default: the stereo metric counts a dropped pixel as wrong, and on the Middlebury
  // pairs both tests drop more right answers than wrong ones (docs/methods/stereo_sgm.md).
  int uniqueness = 0;      // percent; 0 = off
  bool lr_check = false;   // drop pixels whose right-view match disagrees by more than lr_max_diff16
  int lr_max_diff16 = 16;  // 1/16 px units: 16 = 1 px

  void validate() const;  // throws Error naming the field
};

// The device buffers of one image size, made once and reused frame after frame.
class SgmMatcher {
 public:
  SgmMatcher(Backend& backend, const ImageShape& shape, const SgmParams& params);
  ~SgmMatcher();

  // Uploads both views, records the kernels in one submission and downloads the left view's map.
  DisparityMap match(const GrayImage& left, const GrayImage& right);
  // Bytes of device memory the matcher holds (both volumes dominate: 3 bytes per pixel and disparity).
  size_t device_bytes() const;
  const SgmParams& params() const { return params_; }
  // Per-kernel device times of the last match().
  const std::vector<KernelTime>& last_times() const { return times_; }

 private:
  Backend& backend_;
  ImageShape shape_;
  SgmParams params_;
  std::unique_ptr<Buffer> image_[2], census_[2], cost_, sum_, disparity_[2], checked_;
  std::vector<KernelTime> times_;
};

// One pair, one call: SgmMatcher(backend, left.shape, params).match(left, right).
DisparityMap compute_sgm(Backend& backend, const GrayImage& left, const GrayImage& right, const SgmParams& params);

}  // namespace vkp
