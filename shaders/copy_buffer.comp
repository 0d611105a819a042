#version 450
// dst = src, one 32-bit word per invocation: the bandwidth yardstick of bench/.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push { VKP_PUSH_HEADER } pc;
layout(std430, set = 0, binding = 0) readonly buffer Src { uint src[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Dst { uint dst[]; };

void main() {
  uint i = VKP_INVOCATION;
  if (i >= pc.count) return;
  dst[i] = src[i];
}
