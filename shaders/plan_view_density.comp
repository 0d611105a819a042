#version 450
// Seed 004's weighted plan-view density (eqs. 1-2), as kernels_cpu/plan_view_density.cpp: one
// invocation per depth pixel back-projects it, moves it into the floor frame and, when its height
// is in the band, adds its integer weight to the cell below it with an atomic add. Integer
// addition commutes, so the sums are the CPU's whatever order the atomics land in; every float
// step is `precise` (no fused multiply-add, no reordering) and uses only multiplications,
// additions and floor, which Vulkan rounds correctly, so the cell and the weight are the CPU's.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER  // count = image pixels
  uint width;
  uint columns;
  uint rows;
  float inv_fx;
  float inv_fy;
  float cx;
  float cy;
  float min_height;
  float max_height;
  float max_depth;
  float area_scale;
  float inv_cell;
  float x0;
  float z0;
  float rotation[9];  // p_floor = rotation * p_camera + translation, row-major
  float translation[3];
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Depth { float depth[]; };
layout(std430, set = 0, binding = 1) buffer Density { uint density[]; };

precise float row_dot(uint row, float x, float y, float z) {
  precise float a = pc.rotation[3u * row] * x;
  precise float b = pc.rotation[3u * row + 1u] * y;
  precise float c = pc.rotation[3u * row + 2u] * z;
  precise float s = ((a + b) + c) + pc.translation[row];
  return s;
}

void main() {
  uint i = VKP_INVOCATION;
  if (i >= pc.count) return;
  float z = depth[i];
  if (!vkp_is_reading(z) || !(z <= pc.max_depth)) return;
  uint u = i % pc.width;
  uint v = i / pc.width;
  precise float x = ((float(u) - pc.cx) * pc.inv_fx) * z;
  precise float y = ((float(v) - pc.cy) * pc.inv_fy) * z;
  precise float height = row_dot(1u, x, y, z);
  if (!(height >= pc.min_height) || !(height < pc.max_height)) return;
  precise float across = row_dot(0u, x, y, z);
  precise float forward = row_dot(2u, x, y, z);
  precise float fc = floor((across - pc.x0) * pc.inv_cell);
  precise float fr = floor((forward - pc.z0) * pc.inv_cell);
  if (!(fc >= 0.0) || !(fr >= 0.0) || !(fc < float(pc.columns)) || !(fr < float(pc.rows))) return;
  precise float w = floor((z * z) * pc.area_scale + 0.5);
  atomicAdd(density[uint(fr) * pc.columns + uint(fc)], uint(w));
}
