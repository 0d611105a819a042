// CpuBackend's background-model kernels: the references of kernels_cpu/background_*.h and
// kernels_cpu/mask_morphology.h on the backend's host buffers.
#include "kernels_cpu/background_classify.h"
#include "kernels_cpu/background_update.h"
#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/mask_despeckle.h"
#include "kernels_cpu/mask_morphology.h"

namespace vkp {

using cpu_internal::host;

void CpuBackend::run_background_classify(const Buffer& image, const Buffer& state, const BackgroundKernelParams& p,
                                         Buffer& labels) {
  timed("background_classify", [&] {
    cpu::background_classify(host(image).as<const uint8_t>(), host(state).as<const uint32_t>(), p,
                             host(labels).as<uint8_t>(), &pool_);
  });
}

void CpuBackend::run_background_update(const Buffer& image, const Buffer& labels, const BackgroundKernelParams& p,
                                       Buffer& state) {
  timed("background_update", [&] {
    cpu::background_update(host(image).as<const uint8_t>(), host(labels).as<const uint8_t>(), p,
                           host(state).as<uint32_t>(), &pool_);
  });
}

void CpuBackend::run_mask_morphology(const Buffer& src, const MorphologyParams& p, Buffer& dst) {
  timed("mask_morphology", [&] {
    cpu::mask_morphology(host(src).as<const uint8_t>(), p, host(dst).as<uint8_t>(), &pool_);
  });
}

void CpuBackend::run_mask_despeckle(const Buffer& src, const DespeckleParams& p, Buffer& dst) {
  timed("mask_despeckle", [&] { cpu::mask_despeckle(host(src).as<const uint8_t>(), p, host(dst).as<uint8_t>(), &pool_); });
}

}  // namespace vkp
