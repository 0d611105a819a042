// Argument checks of the RDSF trainer's search kernels, shared by both backends.
#include <limits>
#include <string>

#include "engine/core/error.h"
#include "engine/kernels/backend.h"
#include "engine/kernels/backend_checks.h"

namespace vkp {

using checks::require_bytes;

namespace {

void check_invocations(size_t n, const std::string& kernel) {
  require(n <= std::numeric_limits<uint32_t>::max(), kernel + ": " + std::to_string(n) + " invocations exceed 2^32");
}

}  // namespace

void Backend::rdsf_pair_bins(const Buffer& q, const Buffer& pairs, const Buffer& labels, Buffer& codes,
                             const rdsf::PairBinsParams& p) {
  const std::string k = "rdsf_pair_bins";
  require_frame("rdsf_pair_bins");
  require(p.rectangles >= 1 && p.rectangles <= 0xffff, k + ": rectangles must be in 1..65535");
  require(p.bins >= 1 && p.bins <= 256, k + ": bins must be in 1..256");
  require(p.block_samples >= 4 && p.block_samples % 4 == 0, k + ": block_samples must be a positive multiple of 4");
  require(p.samples >= 0 && p.samples <= p.block_samples, k + ": samples must be in 0..block_samples");
  require(p.pairs >= 0, k + ": negative pair count");
  require(p.row_bytes >= 0 && p.row_bytes % 4 == 0, k + ": row_bytes must be a multiple of 4");
  require(p.first_sample >= 0 && p.first_sample % 4 == 0 &&
              static_cast<size_t>(p.first_sample) + rdsf::padded_samples(p.samples) <= static_cast<size_t>(p.row_bytes),
          k + ": first_sample must be a multiple of 4 with first_sample + samples (rounded up to 4) <= row_bytes");
  require(p.lut_bins >= 2 && p.lut_bins <= 128, k + ": lut_bins must be in 2..128");
  check_invocations(static_cast<size_t>(p.pairs) * (rdsf::padded_samples(p.samples) / 4), k);
  require_bytes(q, rdsf::pair_q_bytes(p), k + " q");
  require_bytes(pairs, static_cast<size_t>(p.pairs) * sizeof(uint32_t), k + " pairs");
  require_bytes(labels, rdsf::padded_samples(p.samples), k + " labels");
  require_bytes(codes, rdsf::pair_codes_bytes(p.pairs, p.row_bytes), k + " codes");
  if (p.pairs > 0 && p.samples > 0) run_rdsf_pair_bins(q, pairs, labels, codes, p);
}

void Backend::rdsf_bin_weights(const Buffer& codes, const Buffer& weights, Buffer& sums,
                               const rdsf::BinWeightsParams& p) {
  const std::string k = "rdsf_bin_weights";
  require_frame("rdsf_bin_weights");
  require(p.pairs >= 0 && p.samples >= 0, k + ": negative pair or sample count");
  require(p.row_bytes % 4 == 0 && p.row_bytes >= p.samples, k + ": row_bytes must be a multiple of 4, >= samples");
  require(p.slots >= 1 && p.slots <= 256, k + ": slots must be in 1..256");
  check_invocations(static_cast<size_t>(p.pairs) * 1024, k);
  require_bytes(codes, rdsf::pair_codes_bytes(p.pairs, p.row_bytes), k + " codes");
  require_bytes(weights, static_cast<size_t>(p.samples) * sizeof(uint32_t), k + " weights");
  require_bytes(sums, static_cast<size_t>(p.pairs) * p.slots * sizeof(uint32_t), k + " sums");
  if (p.pairs > 0) run_rdsf_bin_weights(codes, weights, sums, p);
}

}  // namespace vkp
