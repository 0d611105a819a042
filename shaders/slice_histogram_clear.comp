#version 450
// The first pass of slice_histogram: its 256 bins set to 0, so that the counting pass
// (slice_histogram.comp) can add into them.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = 256
} pc;
layout(std430, set = 0, binding = 0) writeonly buffer Histogram { uint histogram[]; };

void main() {
  uint i = VKP_INVOCATION;
  if (i < pc.count) histogram[i] = 0u;
}
