// Seed 002's segment cut-out (eqs. 29-30): the pixels of the disparity image inside a segment's
// columns and disparity range get the segment's label and leave the image. Cutting the segments
// one after another in order is the same as giving each pixel the first segment that holds it,
// which is what this kernel does for all of a frame's segments at once.
#pragma once
#include <cstdint>
#include <span>

#include "engine/kernels/segment_kernels.h"
#include "kernels_cpu/thread_pool.h"

namespace vkp::cpu {

// The first of `segments` whose columns and value range hold pixel (x, v), or -1. v = 0 is in none.
int first_segment(std::span<const SegmentBox> segments, int x, uint16_t v);

// labels[p] = 1 + first_segment (0 for none); rest[p] = disparity[p] where labels[p] = 0, else 0.
void disparity_segment_cut(std::span<const uint16_t> disparity, std::span<const SegmentBox> segments,
                           const DisparitySegmentCutParams& params, std::span<uint16_t> labels,
                           std::span<uint16_t> rest, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
