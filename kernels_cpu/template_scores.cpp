#include "kernels_cpu/template_scores.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "engine/core/error.h"
#include "kernels_cpu/integral_image.h"

namespace vkp::cpu {

namespace {

using Feature = std::array<float, kTemplateFeatureLength>;

}  // namespace

Feature accumulated_features(std::span<const uint32_t> g, int width, const TemplateWindow& win) {
  Feature f{};
  for (int k = 0; k < kTemplateColumns; ++k) {
    const int x0 = template_bin_begin(win.x, win.w, kTemplateColumns, k);
    const int x1 = template_bin_end(win.x, win.w, kTemplateColumns, k);
    f[k] = static_cast<float>(rect_sum(g, width, x0, win.y, x1, win.y + win.h)) /
           static_cast<float>((x1 - x0) * win.h);
  }
  for (int k = 0; k < kTemplateRows; ++k) {
    const int y0 = template_bin_begin(win.y, win.h, kTemplateRows, k);
    const int y1 = template_bin_end(win.y, win.h, kTemplateRows, k);
    f[kTemplateColumns + k] = static_cast<float>(rect_sum(g, width, win.x, y0, win.x + win.w, y1)) /
                              static_cast<float>(win.w * (y1 - y0));
  }
  return f;
}

namespace {

// Normalises v to [0, 1] (all 0 when flat), centres it on its mean and returns its norm.
float normalise_and_centre(float* v, int n) {
  float lo = v[0], hi = v[0];
  for (int i = 1; i < n; ++i) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
  const float range = hi - lo;
  float mean = 0;
  for (int i = 0; i < n; ++i) {
    v[i] = range > 0 ? (v[i] - lo) / range : 0.0f;
    mean += v[i];
  }
  mean /= static_cast<float>(n);
  float norm2 = 0;
  for (int i = 0; i < n; ++i) {
    v[i] -= mean;
    norm2 += v[i] * v[i];
  }
  return std::sqrt(norm2);
}

float ncc(const float* v, float norm, const float* t, int n) {
  if (!(norm > 0)) return 0.0f;
  float dot = 0;
  for (int i = 0; i < n; ++i) dot += v[i] * t[i];
  return dot / norm;
}

// One keypoint's 9-bit code.
uint32_t asc_code(std::span<const uint32_t> mask, const ImageShape& s, int kx, int ky, int side) {
  uint32_t code = 0;
  const int half = side / 2;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int x0 = std::clamp(kx + (j - 1) * side - half, 0, s.width);
      const int y0 = std::clamp(ky + (i - 1) * side - half, 0, s.height);
      const int x1 = std::clamp(kx + (j - 1) * side - half + side, 0, s.width);
      const int y1 = std::clamp(ky + (i - 1) * side - half + side, 0, s.height);
      const int area = (x1 - x0) * (y1 - y0);
      if (area > 0 && 2 * static_cast<int>(rect_sum(mask, s.width, x0, y0, x1, y1)) >= area)
        code |= 1u << (3 * i + j);
    }
  return code;
}

}  // namespace

std::array<uint32_t, kAscSetWords> asc_code_set(const TemplateInputs& in, const TemplateScoreParams& p,
                                                const TemplateWindow& win, uint32_t* keypoints_out) {
  std::array<uint32_t, kAscSetWords> set{};
  const int upper = win.y + std::max(1, win.h * p.asc_upper_percent / 100);
  const int side = asc_cell_side(win.w);
  uint32_t keypoints = 0;
  for (int ky = win.y; ky < upper; ky += p.asc_step)
    for (int kx = win.x; kx < win.x + win.w; kx += p.asc_step) {
      if (in.horizontal[static_cast<size_t>(ky) * p.image.width + kx] < p.asc_edge) continue;
      ++keypoints;
      const uint32_t code = asc_code(in.mask_integral, p.image, kx, ky, side);
      set[code / 32] |= 1u << (code % 32);
    }
  *keypoints_out = keypoints;
  return set;
}

namespace {

void asc_of_window(const TemplateInputs& in, const TemplateScoreParams& p, const TemplateWindow& win,
                   TemplateScore& out) {
  uint32_t keypoints = 0;
  const std::array<uint32_t, kAscSetWords> set = asc_code_set(in, p, win, &keypoints);
  uint32_t kinds = 0;
  for (int w = 0; w < kAscSetWords; ++w) kinds += std::popcount(set[w] & in.codebook[w]);
  out.asc_kinds = kinds;
  out.keypoints = keypoints;
}

}  // namespace

void template_scores(const TemplateInputs& in, const TemplateScoreParams& p, std::span<TemplateScore> out,
                     ThreadPool* pool) {
  p.validate();
  require(in.windows.size() >= static_cast<size_t>(p.windows) && out.size() >= static_cast<size_t>(p.windows) &&
              in.templates.size() >= static_cast<size_t>(p.templates) * kTemplateFeatureLength &&
              in.codebook.size() >= kCodebookWords,
          "template_scores: buffer too small");
  parallel_for(pool, static_cast<size_t>(p.windows), 16, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const TemplateWindow& win = in.windows[i];
      Feature f = accumulated_features(in.gradient_integral, p.image.width, win);
      const float norm_h = normalise_and_centre(f.data(), kTemplateColumns);
      const float norm_v = normalise_and_centre(f.data() + kTemplateColumns, kTemplateRows);
      TemplateScore s;
      s.best = -2.0f;
      for (int t = 0; t < p.templates; ++t) {
        const float* tf = in.templates.data() + static_cast<size_t>(t) * kTemplateFeatureLength;
        const float r_h = ncc(f.data(), norm_h, tf, kTemplateColumns);
        const float r_v = ncc(f.data() + kTemplateColumns, norm_v, tf + kTemplateColumns, kTemplateRows);
        const float r = (r_h + r_v) * 0.5f;
        if (r > s.best) s.best = r, s.pose = static_cast<uint32_t>(t);
      }
      if (p.asc_low < s.best && s.best <= p.asc_high) asc_of_window(in, p, win, s);
      out[i] = s;
    }
  });
}

}  // namespace vkp::cpu
