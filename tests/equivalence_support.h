// Shared pieces of the CPU-vs-Vulkan equivalence suites: random depth frames that hit every
// quantisation branch, and device buffers with guard regions that catch out-of-bounds writes.
#pragma once
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "engine/kernels/backend.h"
#include <vkpeople/frames.hpp>
#include "engine/rdsf/rdsf_model.h"
#include "engine/stereo/stereo_image.h"

namespace vkp::test {

// Depths uniform over [-1, 9] m with holes (NaN, 0, +-inf, denormals) and exact bin edges.
DepthFrame random_depth_frame(int width, int height, uint64_t seed, const DepthBinning& binning = {});

// depth_quantize's output by the plain rule (kernels_cpu's depth_bin_reference), padding included.
std::vector<uint8_t> reference_depth_bins(const DepthFrame& frame, const DepthBinning& binning);

// An RDSF model of `weak` weak classifiers on random rectangle pairs with LUT values uniform in
// [lo, hi]; with `cascade`, every 7th has a rejection threshold that some windows fall below.
rdsf::Model random_rdsf_model(int weak, uint64_t seed, float lo, float hi, bool cascade);

// A w x h mask (gray_bytes) of blocky kLabelForeground regions, so that opening and closing
// have structure to work on, with isolated specks, and kLabelShadow bytes that must count as unset.
std::vector<uint8_t> random_label_mask(int w, int h, double density, uint64_t seed);

// A textured left view and a right view shifted by a disparity that steps across the image
// (0, max_shift / 3, 2 max_shift / 3 by thirds), with noise and a few saturated pixels: matches
// exist, ties and flat patches happen.
StereoPair random_stepped_pair(int w, int h, uint64_t seed, int max_shift);

// A device buffer of `bytes` followed by a guard of sentinel words; check_guard() fails the
// test if a kernel wrote past `bytes`.
class GuardedBuffer {
 public:
  static constexpr uint32_t kSentinel = 0xDEADBEEFu;
  static constexpr size_t kGuardBytes = 4096;

  GuardedBuffer(Backend& backend, size_t bytes);
  Buffer& buffer() { return *buffer_; }
  size_t bytes() const { return bytes_; }
  // Fills the payload with a pattern too, so a kernel that skips writing is caught.
  void fill_payload(uint32_t word);
  template <class T>
  std::vector<T> download() const {
    std::vector<T> out(bytes_ / sizeof(T));
    backend_.download(*buffer_, out.data(), out.size() * sizeof(T));
    return out;
  }
  bool guard_intact() const;

 private:
  Backend& backend_;
  size_t bytes_;
  std::unique_ptr<Buffer> buffer_;
};

}  // namespace vkp::test
