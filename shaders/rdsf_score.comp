#version 450
// RDSF scoring, one work group per window (kernels_cpu/rdsf_score.cpp is the reference).
// The work group evaluates its window's weak classifiers a block of gl_WorkGroupSize.x at a
// time, one per invocation; invocation 0 then adds the block's values in order and applies the
// soft cascade, so the result is the sequential early-exit sum whatever the block size (values
// past the rejection point are computed and dropped).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "integral_lattice.glsl"
layout(local_size_x_id = 0) in;
// The window's 9 x 17 lattice of cell-edge corners, each with its `bins` integral counts, read once
// into shared memory when it fits (the host sets kLattice = 1 and kLatticeWords = 153 x bins):
// every rectangle of the window has its corners on the lattice, so the weak classifiers then read
// shared memory instead of 8 scattered corners of the frame's integral each (kernels_cpu does the
// same). The edges are monotone, so clamping the lattice to the image is the rectangles' clipping.
layout(constant_id = 1) const uint kLattice = 0u;
layout(constant_id = 2) const uint kLatticeWords = 1u;
layout(push_constant) uniform Push {
  VKP_PUSH_HEADER         // count = windows x work-group size
  uint width;
  uint height;
  uint bins;
  uint weak;
  uint lut_bins;
  uint occlusion;
  uint step;
} pc;
layout(std430, set = 0, binding = 0) readonly buffer Integral { uint cells[]; };
layout(std430, set = 0, binding = 1) readonly buffer Windows { int win[]; };   // 28 words each
layout(std430, set = 0, binding = 2) readonly buffer Weak { uint weak[]; };    // 3 + lut_bins words each
layout(std430, set = 0, binding = 3) readonly buffer Rects { uint rects[]; };  // cx | cy << 8 | s << 16
layout(std430, set = 0, binding = 4) writeonly buffer Scores { uint scores[]; };  // 4 words each

const uint WINDOW_WORDS = 28u;
const uint COL = 0u, ROW = 9u, OCCLUDING = 26u, BIN_RANGE = 27u;

shared float partial[gl_WorkGroupSize.x];
shared bool done;
shared uint lattice[kLatticeWords];
const uint LATTICE_COLS = 9u;  // kCellsX + 1
const uint LATTICE_POINTS = 153u;  // (kCellsX + 1) x (kCellsY + 1)

// The cell of lattice line (i, j).
uint cell(uint i, uint j, uint b) { return (j * (lattice_cells(pc.width, pc.step) + 1u) + i) * pc.bins + b; }

// A window cell edge rounded to the integral's lattice: the lattice line and its pixel edge.
uvec2 column_edge(uint w, uint k) {
  uint i = lattice_line(win[w + COL + k], pc.step, pc.width);
  return uvec2(i, lattice_pixel(i, pc.step, pc.width));
}
uvec2 row_edge(uint w, uint k) {
  uint j = lattice_line(win[w + ROW + k], pc.step, pc.height);
  return uvec2(j, lattice_pixel(j, pc.step, pc.height));
}

// A cell rectangle of the window as lattice lines (x0, y0, x1, y1) and its clipped pixel area, as
// kernels_cpu/rdsf_score.cpp clips and rounds.
struct LatticeRect {
  uvec4 lines;
  uint area;
};
LatticeRect lattice_rect(uint w, uint r) {
  uint cx = r & 0xffu, cy = (r >> 8) & 0xffu, s = (r >> 16) & 0xffu;
  uvec2 x0 = column_edge(w, cx), x1 = column_edge(w, cx + s);
  uvec2 y0 = row_edge(w, cy), y1 = row_edge(w, cy + s);
  LatticeRect q;
  q.lines = uvec4(x0.x, y0.x, x1.x, y1.x);
  q.area = (x1.y - x0.y) * (y1.y - y0.y);
  return q;
}

uint rect_count(uvec4 q, uint b) {
  return cells[cell(q.z, q.w, b)] - cells[cell(q.z, q.y, b)] - cells[cell(q.x, q.w, b)] + cells[cell(q.x, q.y, b)];
}

// Lattice point (i, j)'s count of bin b, i.e. the integral at the clamped cell edges.
uint lattice_at(uint i, uint j, uint b) { return lattice[(j * LATTICE_COLS + i) * pc.bins + b]; }

uint lattice_count(uint r, uint b) {
  uint cx = r & 0xffu, cy = (r >> 8) & 0xffu, s = (r >> 16) & 0xffu;
  return lattice_at(cx + s, cy + s, b) - lattice_at(cx + s, cy, b) - lattice_at(cx, cy + s, b) + lattice_at(cx, cy, b);
}

void load_lattice(uint w, uint lane) {
  for (uint k = lane; k < LATTICE_POINTS * pc.bins; k += gl_WorkGroupSize.x) {
    uint point = k / pc.bins, b = k - point * pc.bins;
    uint i = point % LATTICE_COLS, j = point / LATTICE_COLS;
    lattice[k] = cells[cell(column_edge(w, i).x, row_edge(w, j).x, b)];
  }
}

float lut_value(uint base, float s) {
  int k = int(pc.lut_bins);
  precise float x = s * float(k) - 0.5;
  if (!(x > 0.0)) return uintBitsToFloat(weak[base]);
  int i = int(x);
  if (i >= k - 1) return uintBitsToFloat(weak[base + uint(k - 1)]);
  precise float f = x - float(i);
  precise float v = uintBitsToFloat(weak[base + uint(i)]) * (1.0 - f) + uintBitsToFloat(weak[base + uint(i + 1)]) * f;
  return v;
}

float weak_value(uint w, uint t) {
  uint base = t * (3u + pc.lut_bins);
  uint ra = rects[min(weak[base], 491u)], rb = rects[min(weak[base + 1u], 491u)];
  LatticeRect a = lattice_rect(w, ra);
  LatticeRect b = lattice_rect(w, rb);
  uint na = 0u, nb = 0u, occluded = 0u;
  uint occluding = uint(win[w + OCCLUDING]);
  uint range = uint(win[w + BIN_RANGE]), first = range & 0xffffu, end = range >> 16;
  // Bin i of the histogram goes to lane (i - first) mod 8, and the lanes are added in the CPU
  // reference's tree (kernels_cpu/rdsf_score.cpp, bhattacharyya_of).
  precise float lane[8] = float[8](0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  for (uint i = 0u; i < pc.bins; ++i) {
    uint ca = kLattice != 0u ? lattice_count(ra, i) : rect_count(a.lines, i);
    uint cb = kLattice != 0u ? lattice_count(rb, i) : rect_count(b.lines, i);
    if (i < occluding) occluded += ca + cb;
    if (i < first || i >= end) continue;  // outside the histogram (Model::relative_bins)
    na += ca;
    nb += cb;
    lane[(i - first) & 7u] += sqrt(float(ca) * float(cb));
  }
  precise float sum = ((lane[0] + lane[4]) + (lane[2] + lane[6])) + ((lane[1] + lane[5]) + (lane[3] + lane[7]));
  float s = (na == 0u || nb == 0u) ? 0.0 : sum / sqrt(float(na) * float(nb));
  float h = lut_value(base + 3u, s);
  if (pc.occlusion != 0u) {
    uint area = a.area + b.area;
    float rate = area > 0u ? float(occluded) / float(area) : 0.0;
    h *= 1.0 - rate;  // seed 001 eq. 11
  }
  return h;
}

void main() {
  uint window = VKP_INVOCATION / gl_WorkGroupSize.x;  // uniform across the work group
  if (window * gl_WorkGroupSize.x >= pc.count) return;
  uint lane = gl_LocalInvocationID.x;
  uint w = window * WINDOW_WORDS;
  float running = 0.0;
  uint evaluated = 0u, rejected = 0u;
  if (lane == 0u) done = false;
  if (kLattice != 0u) load_lattice(w, lane);
  barrier();
  for (uint first = 0u; first < pc.weak; first += gl_WorkGroupSize.x) {
    uint t = first + lane;
    partial[lane] = t < pc.weak ? weak_value(w, t) : 0.0;
    barrier();
    if (lane == 0u) {
      uint n = min(gl_WorkGroupSize.x, pc.weak - first);
      for (uint i = 0u; i < n; ++i) {
        running += partial[i];
        evaluated = first + i + 1u;
        if (running < uintBitsToFloat(weak[(first + i) * (3u + pc.lut_bins) + 2u])) {
          rejected = 1u;
          break;
        }
      }
      done = rejected != 0u;
    }
    barrier();
    if (done) break;
  }
  if (lane == 0u) {
    scores[window * 4u] = floatBitsToUint(running);
    scores[window * 4u + 1u] = evaluated;
    scores[window * 4u + 2u] = rejected;
    scores[window * 4u + 3u] = 0u;
  }
}
