// The integral-histogram stage of a depth frame as one unit: upload the depth, quantise it and
// build the integral histogram in one submission, leaving the result on the device for the
// kernels that query it (rect_histogram now, RDSF scoring next).
#pragma once
#include <memory>
#include <vector>

#include "engine/kernels/backend.h"
#include <vkpeople/frames.hpp>

namespace vkp {

class DepthHistograms {
 public:
  // step: the integral's lattice pitch in pixels (IntegralHistogramShape::step).
  DepthHistograms(Backend& backend, int width, int height, const DepthBinning& binning = {}, int step = 1);

  // Records upload + depth_quantize + integral_histogram into the current frame; the caller
  // owns the Frame (Backend::begin_frame) so that later kernels can join the same submission.
  void record(const DepthFrame& frame);
  // Convenience: one frame of its own, returning the kernels' device times.
  std::vector<KernelTime> compute(const DepthFrame& frame);

  const IntegralHistogramShape& shape() const { return shape_; }
  const Buffer& integral() const { return *integral_; }
  const Buffer& bins() const { return *bins_; }
  std::vector<uint32_t> download_integral() const;

 private:
  Backend& backend_;
  DepthBinning binning_;
  IntegralHistogramShape shape_;
  std::unique_ptr<Buffer> depth_, bins_, integral_;
};

// FNV-1a 64 of a word array: lets the demo and logs show that two backends agree.
uint64_t fnv1a64(std::span<const uint32_t> words);

}  // namespace vkp
