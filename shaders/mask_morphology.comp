#version 450
// One pass of binary erosion/dilation of the foreground pixels (byte 255) along the rows or the
// columns, window clipped to the image, exactly as kernels_cpu/mask_morphology.cpp: one
// invocation per output word (4 pixels).
//
// When rows are whole words (width % 4 == 0) a word holds 4 pixels of one row, so the column
// pass is a bytewise AND (erode) / OR (dilate) of the 2r+1 words above and below, and the row
// pass reads the 5 words around its own once; otherwise each pixel reads its window byte by byte.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
layout(local_size_x_id = 0) in;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER
  uint width;
  uint height;
  uint dilate;   // 0 = erode, 1 = dilate
  uint radius;   // 1..7 (checked by the host)
  uint columns;  // 0 = along the rows, 1 = along the columns
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Src { uint src[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Dst { uint dst[]; };

// 0xFF in every byte of w that is 0xFF (foreground), 0 in the others: the zero bytes of ~w,
// found without carries between bytes.
uint set_bytes(uint w) {
  uint v = ~w;
  uint zero = ~(((v & 0x7F7F7F7Fu) + 0x7F7F7F7Fu) | v | 0x7F7F7F7Fu);  // 0x80 where v's byte is 0
  return (zero >> 7u) * 0xFFu;
}

bool is_set(uint i) { return ((src[i >> 2u] >> ((i & 3u) * 8u)) & 0xffu) == 255u; }

// The general path: pixel (x, y)'s window read byte by byte.
bool window(uint x, uint y) {
  bool erode = pc.dilate == 0u;
  uint rx = pc.columns == 0u ? pc.radius : 0u, ry = pc.columns == 1u ? pc.radius : 0u;
  uint y0 = y > ry ? y - ry : 0u, y1 = min(y + ry, pc.height - 1u);
  uint x0 = x > rx ? x - rx : 0u, x1 = min(x + rx, pc.width - 1u);
  for (uint ny = y0; ny <= y1; ++ny)
    for (uint nx = x0; nx <= x1; ++nx)
      if (is_set(ny * pc.width + nx) != erode) return !erode;
  return erode;
}

uint general_word(uint t) {
  uint pixels = pc.width * pc.height;
  uint word = 0u;
  for (uint j = 0u; j < 4u; ++j) {
    uint p = 4u * t + j;
    if (p >= pixels) break;
    if (window(p % pc.width, p / pc.width)) word |= 255u << (8u * j);
  }
  return word;
}

// Whole-word rows, column pass: bytewise AND / OR down the column of words.
uint column_word(uint t, uint row_words) {
  bool erode = pc.dilate == 0u;
  uint y = t / row_words, r = pc.radius;
  uint y0 = y > r ? y - r : 0u, y1 = min(y + r, pc.height - 1u);
  uint acc = erode ? 0xFFFFFFFFu : 0u;
  for (uint ny = y0; ny <= y1; ++ny) {
    uint s = set_bytes(src[ny * row_words + t % row_words]);
    acc = erode ? (acc & s) : (acc | s);
  }
  return acc;
}

// Whole-word rows, row pass: the words t-2..t+2 of the same row hold every pixel within 7 of
// this word's four (x0 - 7 >= 4 (t - 2), x0 + 3 + 7 < 4 (t + 3)).
uint row_word(uint t, uint row_words) {
  bool erode = pc.dilate == 0u;
  uint tw = t % row_words, row_start = t - tw, r = pc.radius;
  uint near[5];
  for (int i = 0; i < 5; ++i) {
    int wi = int(tw) + i - 2;
    near[i] = (wi >= 0 && wi < int(row_words)) ? set_bytes(src[row_start + uint(wi)]) : 0u;
  }
  uint word = 0u;
  for (uint j = 0u; j < 4u; ++j) {
    uint x = 4u * tw + j;
    uint x0 = x > r ? x - r : 0u, x1 = min(x + r, pc.width - 1u);
    bool result = erode;
    for (uint c = x0; c <= x1; ++c) {
      bool s = ((near[c / 4u + 2u - tw] >> (8u * (c & 3u))) & 1u) != 0u;
      if (s != erode) {
        result = !erode;
        break;
      }
    }
    if (result) word |= 255u << (8u * j);
  }
  return word;
}

void main() {
  uint t = VKP_INVOCATION;
  if (t >= pc.count) return;
  if ((pc.width & 3u) != 0u) {
    dst[t] = general_word(t);
  } else {
    uint row_words = pc.width / 4u;
    dst[t] = pc.columns == 1u ? column_word(t, row_words) : row_word(t, row_words);
  }
}
