#version 450
// The running mean and variance learn from the frame, exactly as
// kernels_cpu/background_update.cpp: one invocation per pixel, all its channels.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
#include "background_push.glsl"
layout(std430, set = 0, binding = 0) readonly buffer Image { uint image[]; };
layout(std430, set = 0, binding = 1) readonly buffer Labels { uint labels[]; };
layout(std430, set = 0, binding = 2) buffer State { uint state[]; };

uint byte_at(uint w, uint i) { return (w >> ((i & 3u) * 8u)) & 0xffu; }

void main() {
  uint px = VKP_INVOCATION;
  if (px >= pc.count) return;
  bool background = byte_at(labels[px >> 2u], px) == 0u;
  int alpha = int(background ? pc.alpha_bg : pc.alpha_fg);
  int var_min = int(pc.var_min), var_max = int(pc.var_max);
  for (uint c = 0u; c < pc.channels; ++c) {
    uint i = px * pc.channels + c;
    uint x = byte_at(image[i >> 2u], i);
    int mean = int(state[2u * i]);
    int v = int(state[2u * i + 1u]);
    int d = int(x << 8u) - mean;
    int d4 = background_d4(x, uint(mean));
    int s = min(d4 * d4, var_max);
    state[2u * i] = uint(mean + ((alpha * d + 2048) >> 12));
    state[2u * i + 1u] = uint(clamp(v + ((alpha * (s - v) + 2048) >> 12), var_min, var_max));
  }
}
