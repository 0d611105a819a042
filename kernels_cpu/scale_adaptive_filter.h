// The scale-adaptive filter of seed 002 (eqs. 9-16) on the Y-D plane, as two 1D passes whose taps
// come from a table (scale_adaptive_taps) that both backends read, so they use identical weights:
//   depth:   Psi(y, b)     = sum_{o = d_lo(b)}^{d_hi(b)} P(y, b + o) G_d,b(o)            (eq. 14)
//   columns: Psi^(y, b)    = sum_{u = -h(b)}^{h(b)} Psi(y + u, b) G_y,b(u)               (eq. 16)
// Taps that fall outside the plane read zero. Sums run in increasing offset, one multiply and one
// add per tap, the order the shaders use.
#pragma once
#include <cstdint>
#include <span>

#include "kernels_cpu/thread_pool.h"

#include "engine/kernels/yd_plane_layout.h"

namespace vkp::cpu {

// Reads a header or weight word, or 0 past the end of the table: the table is device data, and
// the shader must stay in bounds whatever it holds, so both sides treat a bad index the same way.
inline uint32_t tap_word(std::span<const uint32_t> taps, uint64_t index) {
  return index < taps.size() ? taps[index] : 0u;
}

void scale_adaptive_filter_depth(std::span<const uint32_t> histogram, std::span<const uint32_t> taps,
                                 const YdPlaneShape& plane, std::span<float> psi, ThreadPool* pool = nullptr);
void scale_adaptive_filter_columns(std::span<const float> psi, std::span<const uint32_t> taps,
                                   const YdPlaneShape& plane, std::span<float> psi_hat, ThreadPool* pool = nullptr);

}  // namespace vkp::cpu
