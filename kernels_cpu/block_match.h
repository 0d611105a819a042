// Block matching: for each pixel of the reference view, the disparity whose window in the other
// view costs least (winner take all), with a uniqueness test, a texture test and a sub-pixel
// parabola, all in integers so the CPU and the shader give the same uint16.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/block_matching.h"

namespace vkp::cpu {

// The two views as block_match reads them: prefiltered grey levels (Sad, one byte per pixel) or
// census codes (Census, two words per pixel, engine/kernels/census.h).
struct MatchViews {
  std::span<const uint8_t> left_gray, right_gray;      // Sad
  std::span<const uint32_t> left_codes, right_codes;   // Census
};

// Reference view: left (right_view = false) or right. With s = +1 for the left view and -1 for
// the right, h = block/2 and clamp() holding coordinates inside the image:
//   cost(x, y, d) = sum over |j|,|k| <= h of c(ref(clamp(x+k), clamp(y+j)), other(clamp(x+k - s d), clamp(y+j)))
// c = |a - b| (Sad) or popcount(a xor b) (Census), for candidates d = 0 .. n-1 with
// n = min(max_disparity, x + 1) (left) or min(max_disparity, width - x) (right): the matching
// pixel stays inside the other view. Then pick_disparity below. mask: empty or one byte per pixel,
// 0 = not computed (output 0). Output padding after the last pixel is written 0.
void block_match(const MatchViews& views, std::span<const uint8_t> mask, const BlockMatchParams& params,
                 std::span<uint16_t> disparity, ThreadPool* pool = nullptr);

// The same, pixel by pixel from the definition; slow, obviously right (tests hold block_match to it).
void block_match_reference(const MatchViews& views, std::span<const uint8_t> mask, const BlockMatchParams& params,
                           std::span<uint16_t> disparity);

// The decision shared by both, and mirrored by shaders/block_match.comp, given the n window
// costs of one pixel and (Sad) its texture, the sum over the window of |prefiltered - cap|:
//   best = first d of least cost; 0 ("no match") when texture < texture_threshold, or when
//   uniqueness_percent > 0 and some d with |d - best| > 1 has cost * 100 <= cost[best] * (100 + u);
//   else 16 best + o, o = sign(a) ((32 |a| + q) / (2 q)) with a = cost[best-1] - cost[best+1],
//   q = 2 (cost[best-1] + cost[best+1] - 2 cost[best]) when subpixel, 0 < best < n-1 and q > 0
//   (the parabola's vertex, rounded half away from zero, |o| <= 8), else o = 0;
//   at least 1, so that a match at d = 0 is not read as "no match".
uint16_t pick_disparity(std::span<const uint16_t> cost, uint32_t texture, const BlockMatchParams& params);

}  // namespace vkp::cpu
