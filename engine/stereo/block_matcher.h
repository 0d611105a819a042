// A rectified pair to a disparity map with the block-matching kernels, as one submission:
// prefilter (SAD) or census codes (census), block_match of the left view, and with the
// left-right check also the right view's map and disparity_lr_check. What `vkpeople disparity`,
// the accuracy test and the benchmark run; keeps its device buffers between frames.
#pragma once
#include <memory>
#include <vector>

#include "engine/kernels/backend.h"
#include "engine/stereo/stereo_image.h"

namespace vkp {

class BlockMatcher {
 public:
  BlockMatcher(Backend& backend, const BlockMatchParams& params, bool lr_check);

  // mask: nullptr for the whole frame, else the left view's foreground (nonzero = compute).
  // Throws Error when a view or the mask is not params.shape.
  DisparityMap compute(const GrayImage& left, const GrayImage& right, const GrayImage* mask = nullptr);

  // The kernels' device times of the last compute().
  const std::vector<KernelTime>& last_times() const { return times_; }
  double last_device_ms() const;
  const BlockMatchParams& params() const { return params_; }

 private:
  void upload_image(Buffer& dst, const GrayImage& img, const char* what);

  Backend& backend_;
  BlockMatchParams params_;
  bool lr_check_;
  std::unique_ptr<Buffer> left_, right_, mask_, left_view_, right_view_, left_map_, right_map_, checked_;
  std::vector<KernelTime> times_;
};

}  // namespace vkp
