// Seed 003's slices of the depth-code histogram (eqs. 2-4): empty bins filled from their
// neighbours, local maxima, the second-order maxima among them that stand out by omega, and each
// of those grown down both sides of its mound into a range of codes.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "engine/kernels/depth_slice_layout.h"

namespace vkp::slices {

// Eq. 2 over bins 1..255: an empty bin takes the mean of its neighbours' counts (as counted, so
// that filling does not spread), a missing neighbour (bin 0, the discarded pixels, or past 255)
// counting 0. Bin 0 comes back 0.
std::vector<double> fill_empty_bins(std::span<const uint32_t> histogram);

// Eq. 3: the bins b in 1..255 with h(b-1) < h(b) > h(b+1) (h(0) and h(256) taken as 0), in order.
std::vector<int> local_maxima(const std::vector<double>& h);

// Eq. 4 applied to the sequence of local maxima m_1..m_n (missing ends taken as 0): m_i is kept
// when h(m_{i-1}) < h(m_i) > h(m_{i+1}) and it exceeds either neighbour by more than omega. Its
// first clause compares maxima with maxima, which is what makes them second-order (on adjacent
// bins it would restate eq. 3).
std::vector<int> second_order_maxima(const std::vector<double>& h, const std::vector<int>& maxima, double omega);

// Eq. 4 read on adjacent bins: the local maxima b that exceed h(b-1) or h(b+1) by more than
// omega (its first clause is then eq. 3 again).
std::vector<int> steep_maxima(const std::vector<double>& h, const std::vector<int>& maxima, double omega);

// The slice of a mound: from its peak outwards, bin by bin, while the counts do not rise and stay
// above 0; the last bins reached are its ends.
SliceRange grow_slice(const std::vector<double>& h, int peak);

// Eqs. 2-4 and the growth: the slices of the max_slices highest maxima that eq. 4 keeps (read
// over the maxima, second_order_maxima, or over adjacent bins, steep_maxima), highest first.
std::vector<SliceRange> histogram_slices(std::span<const uint32_t> histogram, double omega, int max_slices,
                                         bool over_maxima);

}  // namespace vkp::slices
