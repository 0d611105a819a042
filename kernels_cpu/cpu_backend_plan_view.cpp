// CpuBackend's plan-view density kernel (seed 004): the reference of kernels_cpu/plan_view_density.h.
#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/plan_view_density.h"

namespace vkp {

using cpu_internal::host;

void CpuBackend::run_plan_view_density(const Buffer& depth, const PlanViewParams& params, Buffer& density) {
  timed("plan_view_density", [&] {
    cpu::plan_view_density(host(depth).as<float>(), params, host(density).as<uint32_t>(), &pool_);
  });
}

}  // namespace vkp
