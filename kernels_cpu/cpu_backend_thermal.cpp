// CpuBackend's thermal filter bank: kernels_cpu/thermal_filter.h on host buffers.
#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/thermal_filter.h"

namespace vkp {

using cpu_internal::host;

void CpuBackend::run_thermal_filter(const Buffer& image, const Buffer& bank, const ThermalFilterParams& params,
                                    Buffer& response) {
  timed("thermal_filter", [&] {
    cpu::thermal_filter(host(image).as<uint16_t>(), host(bank).as<ThermalFilter>(), params,
                        host(response).as<float>(), &pool_);
  });
}

}  // namespace vkp
