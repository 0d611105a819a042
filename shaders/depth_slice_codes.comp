#version 450
// Seed 003's conversion of depth to 8 bits (eq. 1), as engine/kernels/depth_slice_layout.cpp's
// depth_slice_code: 4 pixels per invocation packed into one word (little-endian byte order, as
// the host reads a uint8 array). The products and the difference are `precise` (no fused
// multiply-add) and correctly rounded in Vulkan, so the codes are the CPU's.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = words of the code image
  uint pixels;
  float near_mm;
  float far_mm;
  float codes_per_mm;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Depth { float depth[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Codes { uint words[]; };

uint code_of(float z) {
  if (!vkp_is_reading(z)) return 0u;
  precise float mm = z * 1000.0;
  if (!(mm > pc.near_mm) || !(mm < pc.far_mm)) return 0u;
  precise float code = floor((mm - pc.near_mm) * pc.codes_per_mm);
  return uint(clamp(code, 1.0, 255.0));
}

void main() {
  uint w = VKP_INVOCATION;
  if (w >= pc.count) return;
  uint packed = 0u;
  for (uint k = 0u; k < 4u; ++k) {
    uint i = w * 4u + k;
    if (i < pc.pixels) packed |= code_of(depth[i]) << (8u * k);
  }
  words[w] = packed;
}
