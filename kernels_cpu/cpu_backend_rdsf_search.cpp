// CpuBackend's RDSF training-search kernels: kernels_cpu/rdsf_pair_bins.h and
// kernels_cpu/rdsf_bin_weights.h on host buffers, over the backend's thread pool (the output does
// not depend on how many threads it has).

#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/rdsf_bin_weights.h"
#include "kernels_cpu/rdsf_pair_bins.h"

namespace vkp {

using cpu_internal::host;

void CpuBackend::run_rdsf_pair_bins(const Buffer& q, const Buffer& pairs, const Buffer& labels, Buffer& codes,
                                    const rdsf::PairBinsParams& p) {
  timed("rdsf_pair_bins", [&] {
    cpu::rdsf_pair_bins(host(q).as<uint16_t>(), host(pairs).as<uint32_t>(), host(labels).as<uint8_t>(),
                        host(codes).as<uint8_t>(), p, &pool_);
  });
}

void CpuBackend::run_rdsf_bin_weights(const Buffer& codes, const Buffer& weights, Buffer& sums,
                                      const rdsf::BinWeightsParams& p) {
  timed("rdsf_bin_weights", [&] {
    cpu::rdsf_bin_weights(host(codes).as<uint8_t>(), host(weights).as<uint32_t>(), host(sums).as<uint32_t>(), p,
                          &pool_);
  });
}

}  // namespace vkp
