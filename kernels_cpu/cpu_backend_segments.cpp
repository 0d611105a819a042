// CpuBackend's segmentation kernels: kernels_cpu/disparity_floor_cut.h and
// kernels_cpu/disparity_segment_cut.h on host buffers.
#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/disparity_floor_cut.h"
#include "kernels_cpu/disparity_segment_cut.h"

namespace vkp {

using cpu_internal::host;

namespace {

// The half word after an odd pixel count: written as the shaders write it.
void clear_padding(std::span<uint16_t> packed, size_t pixels) {
  for (size_t i = pixels; i < packed.size(); ++i) packed[i] = 0;
}

}  // namespace

void CpuBackend::run_disparity_floor_cut(const Buffer& disparity, const DisparityFloorCutParams& p, Buffer& out) {
  timed("disparity_floor_cut", [&] {
    const size_t pixels = p.image.pixels(), n = disparity_bytes(pixels) / 2;
    const auto dst = host(out).as<uint16_t>().first(n);
    cpu::disparity_floor_cut(host(disparity).as<const uint16_t>().first(pixels), p, dst.first(pixels), &pool_);
    clear_padding(dst, pixels);
  });
}

void CpuBackend::run_disparity_segment_cut(const Buffer& disparity, const Buffer& segments,
                                           const DisparitySegmentCutParams& p, Buffer& labels, Buffer& rest) {
  timed("disparity_segment_cut", [&] {
    const size_t pixels = p.image.pixels(), n = disparity_bytes(pixels) / 2;
    const auto l = host(labels).as<uint16_t>().first(n), r = host(rest).as<uint16_t>().first(n);
    cpu::disparity_segment_cut(host(disparity).as<const uint16_t>().first(pixels),
                               host(segments).as<const SegmentBox>().first(static_cast<size_t>(p.segments)), p,
                               l.first(pixels), r.first(pixels), &pool_);
    clear_padding(l, pixels);
    clear_padding(r, pixels);
  });
}

}  // namespace vkp
