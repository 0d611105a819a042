#version 450
// The first pass of plan_view_density: every cell of the density grid set to 0, so that the
// scatter pass (plan_view_density.comp) can add into it.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = grid cells
} pc;
layout(std430, set = 0, binding = 0) writeonly buffer Density { uint density[]; };

void main() {
  uint i = VKP_INVOCATION;
  if (i < pc.count) density[i] = 0u;
}
