// CpuBackend's census and semi-global matching kernels: the references in kernels_cpu/.
#include "kernels_cpu/census_transform.h"
#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/sgm_aggregate.h"
#include "kernels_cpu/sgm_cost.h"
#include "kernels_cpu/sgm_select.h"

namespace vkp {

using cpu_internal::host;

void CpuBackend::run_census_transform(const Buffer& image, Buffer& codes, const ImageShape& shape) {
  timed("census_transform", [&] {
    cpu::census_transform(host(image).as<uint8_t>().first(shape.pixels()), shape,
                          host(codes).as<uint32_t>().first(shape.pixels() * kCensusWords), &pool_);
  });
}

void CpuBackend::run_sgm_cost(const Buffer& census_left, const Buffer& census_right, Buffer& cost,
                              const SgmCostParams& p) {
  timed("sgm_cost", [&] {
    const size_t words = p.shape.pixels() * kCensusWords;
    cpu::sgm_cost(host(census_left).as<uint32_t>().first(words), host(census_right).as<uint32_t>().first(words), p,
                  host(cost).as<uint8_t>().first(sgm_cost_bytes(p.shape.pixels(), p.disparities)), &pool_);
  });
}

void CpuBackend::run_sgm_aggregate(const Buffer& cost, Buffer& sum, const SgmAggregateParams& p) {
  timed("sgm_aggregate", [&] {
    const size_t entries = p.shape.pixels() * static_cast<size_t>(p.disparities);
    cpu::sgm_aggregate(host(cost).as<uint8_t>().first(entries), p, host(sum).as<uint16_t>().first(entries), &pool_);
  });
}

void CpuBackend::run_sgm_select(const Buffer& sum, Buffer& left, Buffer* right, const SgmSelectParams& p) {
  timed("sgm_select", [&] {
    const size_t entries = p.shape.pixels() * static_cast<size_t>(p.disparities);
    const size_t halves = disparity_bytes(p.shape.pixels()) / 2;
    cpu::sgm_select(host(sum).as<uint16_t>().first(entries), p, host(left).as<uint16_t>().first(halves),
                    right ? host(*right).as<uint16_t>().first(halves) : std::span<uint16_t>(), &pool_);
  });
}

}  // namespace vkp
