#include "kernels_cpu/slice_histogram.h"

#include <algorithm>
#include <array>
#include <mutex>

#include "engine/core/error.h"

namespace vkp::cpu {

void slice_histogram(std::span<const uint8_t> codes, size_t pixels, std::span<uint32_t> histogram, ThreadPool* pool) {
  require(codes.size() >= pixels && histogram.size() >= static_cast<size_t>(kSliceBins),
          "slice_histogram: buffer too small");
  std::fill_n(histogram.begin(), kSliceBins, 0u);
  std::mutex mutex;
  // Each chunk counts into its own bins; integer sums, so the split does not change the result.
  const auto body = [&](size_t begin, size_t end) {
    std::array<uint32_t, kSliceBins> local{};
    for (size_t i = begin; i < end; ++i) ++local[codes[i]];
    std::lock_guard lock(mutex);
    for (int b = 0; b < kSliceBins; ++b) histogram[static_cast<size_t>(b)] += local[static_cast<size_t>(b)];
  };
  if (pool != nullptr)
    pool->parallel_for(pixels, 65536, body);
  else
    body(0, pixels);
}

}  // namespace vkp::cpu
