#version 450
// The RDSF trainer's per-boost codes (kernels_cpu/rdsf_pair_bins.cpp is the reference): one
// invocation per (pair, 4 samples), so each writes one whole word of codes. S is a uint32 sum of
// 16-bit products, exact in any order, so the codes equal the CPU's bit for bit.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER   // count = pairs x quads
  uint quads;       // ceil(samples / 4)
  uint samples;
  uint rectangles;
  uint bins;
  uint block_samples;
  uint row_words;   // row_bytes / 4
  uint first_word;  // first_sample / 4
  uint lut_bins;
  uint divisor;     // pair_bin_divisor(lut_bins)
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Q { uint q[]; };            // uint16, 2 per word
layout(std430, set = 0, binding = 1) readonly buffer Pairs { uint pairs[]; };    // a | b << 16
layout(std430, set = 0, binding = 2) readonly buffer Labels { uint labels[]; };  // uint8, 4 per word
layout(std430, set = 0, binding = 3) writeonly buffer Codes { uint codes[]; };             // uint8, 4 per word

uvec4 unpack_quad(uint w0, uint w1) { return uvec4(w0 & 0xffffu, w0 >> 16, w1 & 0xffffu, w1 >> 16); }

void main() {
  uint idx = VKP_INVOCATION;
  if (idx >= pc.count) return;
  uint p = idx / pc.quads, j = idx - p * pc.quads;
  uint ab = pairs[p];
  uint a = min(ab & 0xffffu, pc.rectangles - 1u), b = min(ab >> 16, pc.rectangles - 1u);
  uint row = pc.block_samples / 2u;  // words per (rectangle, bin) row of q
  uint wa = a * pc.bins * row + 2u * j, wb = b * pc.bins * row + 2u * j;
  uvec4 s = uvec4(0u);
  for (uint n = 0u; n < pc.bins; ++n) {
    s += unpack_quad(q[wa], q[wa + 1u]) * unpack_quad(q[wb], q[wb + 1u]);
    wa += row;
    wb += row;
  }
  uvec4 bin = min(s / pc.divisor, uvec4(pc.lut_bins - 1u));
  uint lw = labels[j];
  uvec4 positive = uvec4(notEqual(uvec4(lw & 0xffu, (lw >> 8) & 0xffu, (lw >> 16) & 0xffu, lw >> 24), uvec4(0u)));
  uvec4 code = bin + pc.lut_bins * positive;
  uint word = 0u;
  for (uint k = 0u; k < 4u; ++k)
    if (4u * j + k < pc.samples) word |= code[k] << (8u * k);
  codes[p * pc.row_words + pc.first_word + j] = word;
}
