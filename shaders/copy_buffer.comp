#version 450
// dst = src: the bandwidth yardstick of bench/. The body moves 16 bytes per invocation through
// uvec4 views (full-width loads and stores on GPUs and in lavapipe's SIMD lanes); the last
// words that do not fill a uvec4 go through uint views of the same buffers.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint vec4s;  // uvec4s in the body; invocations past it copy one tail word each
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Src4 { uvec4 src4[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Dst4 { uvec4 dst4[]; };
layout(std430, set = 0, binding = 2) readonly buffer Src1 { uint src1[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Dst1 { uint dst1[]; };

void main() {
  uint i = VKP_INVOCATION;
  if (i >= pc.count) return;
  if (i < pc.vec4s) {
    dst4[i] = src4[i];
  } else {
    uint w = pc.vec4s * 4u + (i - pc.vec4s);
    dst1[w] = src1[w];
  }
}
