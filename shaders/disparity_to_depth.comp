#version 450
// Disparity (uint16, 16 d) to depth in metres, one invocation per pixel: z = fx B 16 / v, the
// same float multiply and divide as kernels_cpu/disparity_to_depth.cpp (within the divide's
// precision: the equivalence test states the tolerance).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  float fx_baseline_16;  // fx * baseline * 16, rounded to float on the host
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Disparity { uint disparity[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Depth { float depth[]; };

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  uint v = (disparity[t >> 1] >> ((t & 1u) * 16u)) & 0xffffu;
  depth[t] = v == 0u ? 0.0 : pc.fx_baseline_16 / float(v);
}
