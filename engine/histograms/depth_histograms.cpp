#include "engine/histograms/depth_histograms.h"

#include <string>

#include "engine/core/error.h"

namespace vkp {

DepthHistograms::DepthHistograms(Backend& backend, int width, int height, const DepthBinning& binning, int step)
    : backend_(backend), binning_(binning), shape_{width, height, binning.bins, step} {
  binning.validate();
  require(width > 0 && height > 0, "depth histograms: empty image (" + std::to_string(width) + "x" +
                                       std::to_string(height) + ")");
  require(step >= 1 && step <= IntegralHistogramShape::kMaxStep,
          "depth histograms: step must be 1.." + std::to_string(IntegralHistogramShape::kMaxStep) + ", got " +
              std::to_string(step));
  const size_t pixels = static_cast<size_t>(width) * height;
  depth_ = backend.create_buffer(pixels * sizeof(float));
  bins_ = backend.create_buffer(depth_bins_bytes(pixels));
  integral_ = backend.create_buffer(shape_.bytes());
}

void DepthHistograms::record(const DepthFrame& f) {
  require(f.width == shape_.width && f.height == shape_.height,
          f.source + ": frame is " + std::to_string(f.width) + "x" + std::to_string(f.height) + ", expected " +
              std::to_string(shape_.width) + "x" + std::to_string(shape_.height));
  require(f.depth_m.size() == static_cast<size_t>(f.width) * f.height, f.source + ": depth buffer size mismatch");
  backend_.upload(*depth_, f.depth_m.data(), f.depth_m.size() * sizeof(float));
  backend_.depth_quantize(*depth_, *bins_, {static_cast<int>(f.depth_m.size()), binning_});
  backend_.integral_histogram(*bins_, *integral_, shape_);
}

std::vector<KernelTime> DepthHistograms::compute(const DepthFrame& frame) {
  Frame recording = backend_.begin_frame();
  record(frame);
  return recording.submit();
}

std::vector<uint32_t> DepthHistograms::download_integral() const {
  std::vector<uint32_t> out(shape_.words());
  backend_.download(*integral_, out.data(), out.size() * sizeof(uint32_t));
  return out;
}

uint64_t fnv1a64(std::span<const uint32_t> words) {
  uint64_t h = 1469598103934665603ull;
  for (uint32_t w : words)
    for (int k = 0; k < 4; ++k) {
      h ^= (w >> (8 * k)) & 0xffu;
      h *= 1099511628211ull;
    }
  return h;
}

}  // namespace vkp
