#version 450
// Background subtraction labels, exactly as kernels_cpu/background_classify.cpp: one invocation
// per output word (4 pixels), so that no two invocations write the same word.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
#include "background_push.glsl"
layout(std430, set = 0, binding = 0) readonly buffer Image { uint image[]; };
layout(std430, set = 0, binding = 1) readonly buffer State { uint state[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Labels { uint labels[]; };

const uint kBackground = 0u, kShadow = 127u, kForeground = 255u;

uint image_byte(uint i) { return (image[i >> 2u] >> ((i & 3u) * 8u)) & 0xffu; }

// The running state of a shadow test: ratio range and whether every ratio was defined and in range.
uint r_lo, r_hi;
bool r_ok;
void ratio_reset() { r_lo = 0xffffffffu; r_hi = 0u; r_ok = true; }
void ratio_add(uint x, uint mean) {
  if (mean < pc.shadow_min_mean) { r_ok = false; return; }
  uint r = (x << 16u) / mean;
  if (r < pc.shadow_lo || r > pc.shadow_hi) r_ok = false;
  r_lo = min(r_lo, r);
  r_hi = max(r_hi, r);
}
bool ratio_shadow() { return r_ok && r_hi - r_lo <= pc.shadow_spread; }

uint classify_grey(uint x, uint y) {
  uint i = y * pc.width + x;
  if (!background_outside(image_byte(i), state[2u * i], state[2u * i + 1u])) return kBackground;
  ratio_reset();
  uint y0 = y > 0u ? y - 1u : 0u, y1 = min(y + 1u, pc.height - 1u);
  uint x0 = x > 0u ? x - 1u : 0u, x1 = min(x + 1u, pc.width - 1u);
  for (uint ny = y0; ny <= y1; ++ny)
    for (uint nx = x0; nx <= x1; ++nx) {
      uint n = ny * pc.width + nx;
      ratio_add(image_byte(n), state[2u * n]);
    }
  return ratio_shadow() ? kShadow : kForeground;
}

uint classify_colour(uint pixel) {
  bool outside = false;
  ratio_reset();
  for (uint c = 0u; c < pc.channels; ++c) {
    uint i = pixel * pc.channels + c;
    uint x = image_byte(i);
    outside = outside || background_outside(x, state[2u * i], state[2u * i + 1u]);
    ratio_add(x, state[2u * i]);
  }
  if (!outside) return kBackground;
  return ratio_shadow() ? kShadow : kForeground;
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint pixels = pc.width * pc.height;
  uint word = 0u;
  for (uint j = 0u; j < 4u; ++j) {
    uint p = 4u * t + j;
    if (p >= pixels) break;
    uint label = pc.channels == 1u ? classify_grey(p % pc.width, p / pc.width) : classify_colour(p);
    word |= label << (8u * j);
  }
  labels[t] = word;
}
