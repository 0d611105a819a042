// CpuBackend's Y-D plane kernels (seed 002): the references of kernels_cpu/yd_histogram.h and
// kernels_cpu/scale_adaptive_filter.h on host buffers.
#include "engine/core/error.h"
#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/scale_adaptive_filter.h"
#include "kernels_cpu/yd_histogram.h"

namespace vkp {

using cpu_internal::host;

void CpuBackend::run_yd_histogram(const Buffer& disparity, const ImageShape& image, const Buffer& row_limits,
                                  const YdPlaneShape& plane, Buffer& histogram) {
  timed("yd_histogram", [&] {
    cpu::yd_histogram(host(disparity).as<uint16_t>(), image, host(row_limits).as<int32_t>(), plane,
                      host(histogram).as<uint32_t>(), &pool_);
  });
}

void CpuBackend::run_scale_adaptive_filter(const Buffer& histogram, const Buffer& taps, size_t tap_words,
                                           const YdPlaneShape& plane, Buffer& psi, Buffer& psi_hat) {
  const auto table = host(taps).as<uint32_t>().first(tap_words);
  timed("scale_adaptive_filter_depth", [&] {
    cpu::scale_adaptive_filter_depth(host(histogram).as<uint32_t>(), table, plane, host(psi).as<float>(), &pool_);
  });
  timed("scale_adaptive_filter_columns", [&] {
    cpu::scale_adaptive_filter_columns(host(psi).as<float>(), table, plane, host(psi_hat).as<float>(), &pool_);
  });
}

}  // namespace vkp
