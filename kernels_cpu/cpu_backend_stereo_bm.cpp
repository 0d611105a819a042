// CpuBackend's block-matching family: stereo_prefilter, block_match, disparity_lr_check,
// disparity_to_depth (engine/kernels/backend.h).
#include "engine/kernels/census.h"
#include "kernels_cpu/block_match.h"
#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/disparity_lr_check.h"
#include "kernels_cpu/disparity_to_depth.h"
#include "kernels_cpu/stereo_prefilter.h"

namespace vkp {

using cpu_internal::host;

void CpuBackend::run_stereo_prefilter(const Buffer& image, Buffer& filtered, const ImageShape& shape, int cap) {
  timed("stereo_prefilter", [&] {
    cpu::stereo_prefilter(host(image).as<uint8_t>(), shape, cap,
                          host(filtered).as<uint8_t>().first(gray_bytes(shape.pixels())), &pool_);
  });
}

void CpuBackend::run_block_match(const Buffer& left, const Buffer& right, const Buffer* mask, Buffer& disparity,
                                 const BlockMatchParams& p) {
  timed("block_match", [&] {
    cpu::MatchViews v;
    if (p.cost == MatchCost::Sad) {
      v.left_gray = host(left).as<const uint8_t>().first(p.shape.pixels());
      v.right_gray = host(right).as<const uint8_t>().first(p.shape.pixels());
    } else {
      v.left_codes = host(left).as<const uint32_t>().first(census_bytes(p.shape.pixels()) / 4);
      v.right_codes = host(right).as<const uint32_t>().first(census_bytes(p.shape.pixels()) / 4);
    }
    std::span<const uint8_t> m;
    if (mask != nullptr) m = host(*mask).as<const uint8_t>().first(p.shape.pixels());
    cpu::block_match(v, m, p, host(disparity).as<uint16_t>().first(disparity_bytes(p.shape.pixels()) / 2), &pool_);
  });
}

void CpuBackend::run_disparity_lr_check(const Buffer& left, const Buffer& right, Buffer& out, const ImageShape& shape,
                                        int max_diff16) {
  timed("disparity_lr_check", [&] {
    const size_t n = disparity_bytes(shape.pixels()) / 2;
    cpu::disparity_lr_check(host(left).as<const uint16_t>().first(n), host(right).as<const uint16_t>().first(n), shape,
                            max_diff16, host(out).as<uint16_t>().first(n), &pool_);
  });
}

void CpuBackend::run_disparity_to_depth(const Buffer& disparity, Buffer& depth, const DisparityToDepthParams& p) {
  timed("disparity_to_depth", [&] {
    cpu::disparity_to_depth(host(disparity).as<const uint16_t>().first(p.shape.pixels()), p,
                            host(depth).as<float>().first(p.shape.pixels()), &pool_);
  });
}

}  // namespace vkp
