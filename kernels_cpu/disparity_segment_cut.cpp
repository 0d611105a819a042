#include "kernels_cpu/disparity_segment_cut.h"

namespace vkp::cpu {

int first_segment(std::span<const SegmentBox> segments, int x, uint16_t v) {
  if (v == 0) return -1;
  for (size_t k = 0; k < segments.size(); ++k) {
    const SegmentBox& s = segments[k];
    if (x >= s.col_lo && x <= s.col_hi && v >= s.value_lo && v <= s.value_hi) return static_cast<int>(k);
  }
  return -1;
}

void disparity_segment_cut(std::span<const uint16_t> disparity, std::span<const SegmentBox> segments,
                           const DisparitySegmentCutParams& p, std::span<uint16_t> labels, std::span<uint16_t> rest,
                           ThreadPool* pool) {
  const size_t width = static_cast<size_t>(p.image.width);
  const auto boxes = segments.first(static_cast<size_t>(p.segments));
  parallel_for(pool, static_cast<size_t>(p.image.height), 16, [&](size_t first, size_t end) {
    for (size_t y = first; y < end; ++y)
      for (size_t x = 0; x < width; ++x) {
        const size_t i = y * width + x;
        const int k = first_segment(boxes, static_cast<int>(x), disparity[i]);
        labels[i] = static_cast<uint16_t>(k + 1);
        rest[i] = k < 0 ? disparity[i] : 0;
      }
  });
}

}  // namespace vkp::cpu
