// Inputs of the RDSF trainer's search tests: q tables (rectangles' square-rooted histograms)
// generated on the search's fixed-point grid, or read from the real five_people frame.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "train/rdsf/pair_search.h"

namespace vkp::test {

struct SearchTable {
  int bins = 0, samples = 0;
  std::vector<std::vector<float>> q;  // [rectangle][sample · bins + n]
  std::vector<int8_t> labels;
  rdsf::SqrtHistograms view() const;
  int rectangles() const { return static_cast<int>(q.size()); }
};

// Normalised random histograms (mostly a few occupied bins, some empty rectangles) whose q values
// are multiples of 2^-15, so the search's fixed point holds them exactly; random labels.
SearchTable random_search_table(int rectangles, int bins, int samples, uint64_t seed);

// The 492 rectangles of `windows` random windows of the real frame at `pcd` (labels alternate).
SearchTable five_people_table(const std::string& pcd, int windows, uint64_t seed);

// q in the rdsf_pair_bins layout, [rectangle][bin][block_samples], for samples [first, first + count).
std::vector<uint16_t> kernel_q(const SearchTable& t, int first, int count, int block_samples);

// Every pair (a < b) of `rectangles`, row-major over a.
std::vector<std::pair<int, int>> pairs_of(int rectangles);

}  // namespace vkp::test
