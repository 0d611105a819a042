// CpuBackend's depth-slice kernels (seed 003): the references of kernels_cpu/depth_slice_codes.h,
// kernels_cpu/slice_histogram.h and kernels_cpu/slice_masks.h on host buffers.
#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/depth_slice_codes.h"
#include "kernels_cpu/slice_histogram.h"
#include "kernels_cpu/slice_masks.h"

namespace vkp {

using cpu_internal::host;

void CpuBackend::run_depth_slice_codes(const Buffer& depth, Buffer& codes, const DepthSliceParams& params) {
  timed("depth_slice_codes",
        [&] { cpu::depth_slice_codes(host(depth).as<float>(), params, host(codes).as<uint8_t>(), &pool_); });
}

void CpuBackend::run_slice_histogram(const Buffer& codes, const ImageShape& image, Buffer& histogram) {
  timed("slice_histogram", [&] {
    cpu::slice_histogram(host(codes).as<uint8_t>(), image.pixels(), host(histogram).as<uint32_t>(), &pool_);
  });
}

void CpuBackend::run_slice_masks(const Buffer& codes, const ImageShape& image, std::span<const SliceRange> slices,
                                 Buffer& masks) {
  timed("slice_masks", [&] {
    cpu::slice_masks(host(codes).as<uint8_t>(), image.pixels(), slices, host(masks).as<uint32_t>(), &pool_);
  });
}

}  // namespace vkp
