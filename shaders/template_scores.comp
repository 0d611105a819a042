#version 450
// Seed 000's window features, as kernels_cpu/template_scores.cpp, one invocation per window: the
// two accumulated gradient features from the gradient's integral image, normalised to [0, 1],
// R = (R_NCC,H + R_NCC,V) / 2 against each template (best kept), and inside the cascade's band
// the window's asc codes against the codebook. The float steps follow the CPU reference in
// order and are `precise` (no fused multiply-adds); Vulkan's division and sqrt are not correctly
// rounded, so R agrees within the tolerance the reference states and the counts exactly.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = windows
  uint width;
  uint height;
  uint templates;
  float asc_low;
  float asc_high;
  uint asc_upper_percent;
  uint asc_step;
  uint asc_edge;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Gradient { uint gradient[]; };
layout(std430, set = 0, binding = 1) readonly buffer Mask { uint mask[]; };
layout(std430, set = 0, binding = 2) readonly buffer Horizontal { uint horizontal[]; };
layout(std430, set = 0, binding = 3) readonly buffer Windows { ivec4 windows[]; };
layout(std430, set = 0, binding = 4) readonly buffer Templates { float templates[]; };
layout(std430, set = 0, binding = 5) readonly buffer Codebook { uint codebook[17]; };
struct Score {
  float best;
  uint pose;
  uint asc_kinds;
  uint keypoints;
};
layout(std430, set = 0, binding = 6) writeonly buffer Scores { Score scores[]; };

const int kColumns = 16;
const int kRows = 32;
const int kLength = kColumns + kRows;

uint gradient_sum(int x0, int y0, int x1, int y1) {
  uint s = pc.width + 1u;
  return gradient[uint(y1) * s + uint(x1)] - gradient[uint(y0) * s + uint(x1)] - gradient[uint(y1) * s + uint(x0)] +
         gradient[uint(y0) * s + uint(x0)];
}

uint mask_sum(int x0, int y0, int x1, int y1) {
  uint s = pc.width + 1u;
  return mask[uint(y1) * s + uint(x1)] - mask[uint(y0) * s + uint(x1)] - mask[uint(y1) * s + uint(x0)] +
         mask[uint(y0) * s + uint(x0)];
}

int bin_begin(int start, int len, int bins, int k) { return start + k * len / bins; }
int bin_end(int start, int len, int bins, int k) {
  int e = start + (k + 1) * len / bins;
  int b = bin_begin(start, len, bins, k);
  return e > b ? e : b + 1;
}

float f[kLength];

// Normalises f[first, first + n) to [0, 1], centres it and returns its norm.
float normalise_and_centre(int first, int n) {
  float lo = f[first], hi = f[first];
  for (int i = 1; i < n; ++i) {
    lo = min(lo, f[first + i]);
    hi = max(hi, f[first + i]);
  }
  precise float range = hi - lo;
  precise float mean = 0.0;
  for (int i = 0; i < n; ++i) {
    f[first + i] = range > 0.0 ? (f[first + i] - lo) / range : 0.0;
    mean += f[first + i];
  }
  mean /= float(n);
  precise float norm2 = 0.0;
  for (int i = 0; i < n; ++i) {
    f[first + i] -= mean;
    norm2 += f[first + i] * f[first + i];
  }
  return sqrt(norm2);
}

float ncc(int first, float norm, uint t, int n) {
  if (!(norm > 0.0)) return 0.0;
  precise float dot = 0.0;
  for (int i = 0; i < n; ++i) dot += f[first + i] * templates[t + uint(i)];
  return dot / norm;
}

uint asc_code(int kx, int ky, int side) {
  uint code = 0u;
  int half_side = side / 2;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int x0 = clamp(kx + (j - 1) * side - half_side, 0, int(pc.width));
      int y0 = clamp(ky + (i - 1) * side - half_side, 0, int(pc.height));
      int x1 = clamp(kx + (j - 1) * side - half_side + side, 0, int(pc.width));
      int y1 = clamp(ky + (i - 1) * side - half_side + side, 0, int(pc.height));
      int area = (x1 - x0) * (y1 - y0);
      if (area > 0 && 2 * int(mask_sum(x0, y0, x1, y1)) >= area) code |= 1u << uint(3 * i + j);
    }
  return code;
}

uint horizontal_at(int x, int y) {
  uint k = uint(y) * pc.width + uint(x);
  return (horizontal[k >> 1u] >> ((k & 1u) * 16u)) & 0xffffu;
}

void main() {
  uint i = VKP_INVOCATION;
  if (i >= pc.count) return;
  ivec4 win = windows[i];  // x, y, w, h
  for (int k = 0; k < kColumns; ++k) {
    int x0 = bin_begin(win.x, win.z, kColumns, k), x1 = bin_end(win.x, win.z, kColumns, k);
    f[k] = float(gradient_sum(x0, win.y, x1, win.y + win.w)) / float((x1 - x0) * win.w);
  }
  for (int k = 0; k < kRows; ++k) {
    int y0 = bin_begin(win.y, win.w, kRows, k), y1 = bin_end(win.y, win.w, kRows, k);
    f[kColumns + k] = float(gradient_sum(win.x, y0, win.x + win.z, y1)) / float(win.z * (y1 - y0));
  }
  float norm_h = normalise_and_centre(0, kColumns);
  float norm_v = normalise_and_centre(kColumns, kRows);
  Score s = Score(-2.0, 0u, 0u, 0u);
  for (uint t = 0u; t < pc.templates; ++t) {
    uint base = t * uint(kLength);
    float r_h = ncc(0, norm_h, base, kColumns);
    float r_v = ncc(kColumns, norm_v, base + uint(kColumns), kRows);
    precise float r = (r_h + r_v) * 0.5;
    if (r > s.best) {
      s.best = r;
      s.pose = t;
    }
  }
  if (pc.asc_low < s.best && s.best <= pc.asc_high) {
    uint set[16];
    for (int w = 0; w < 16; ++w) set[w] = 0u;
    int upper = win.y + max(1, win.w * int(pc.asc_upper_percent) / 100);
    int side = win.z / 8 > 1 ? win.z / 8 : 1;
    int step = int(pc.asc_step);
    for (int ky = win.y; ky < upper; ky += step)
      for (int kx = win.x; kx < win.x + win.z; kx += step) {
        if (horizontal_at(kx, ky) < pc.asc_edge) continue;
        ++s.keypoints;
        uint code = asc_code(kx, ky, side);
        set[code / 32u] |= 1u << (code % 32u);
      }
    for (int w = 0; w < 16; ++w) s.asc_kinds += uint(bitCount(set[w] & codebook[w]));
  }
  scores[i] = s;
}
