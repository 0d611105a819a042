#include "kernels_cpu/cpu_backend.h"

#include <chrono>
#include <cstring>
#include <new>
#include <string>

#include "engine/core/error.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/depth_quantize.h"
#include "kernels_cpu/integral_histogram.h"
#include "kernels_cpu/rdsf_score.h"
#include "kernels_cpu/rect_histogram.h"

namespace vkp {

using cpu_internal::host;
using cpu_internal::HostBuffer;

CpuBackend::CpuBackend(unsigned threads)
    : pool_(threads), census_(std::make_shared<cpu_internal::BufferCensus>()) {}

DeviceInfo CpuBackend::device() const {
  return {"cpu", "cpu: reference kernels, " + std::to_string(pool_.size()) + (pool_.size() == 1 ? " thread" : " threads")};
}

std::unique_ptr<Buffer> CpuBackend::create_buffer(size_t bytes) { return std::make_unique<HostBuffer>(bytes, census_); }

BackendUsage CpuBackend::usage() const { return {census_->buffers(), census_->bytes(), 0, 0}; }

void CpuBackend::run_upload(Buffer& dst, const void* src, size_t bytes, size_t offset) {
  std::memcpy(host(dst).data() + offset, src, bytes);
}

void CpuBackend::run_download(const Buffer& src, void* dst, size_t bytes, size_t offset) {
  std::memcpy(dst, host(src).data() + offset, bytes);
}

void CpuBackend::run_begin_frame() { times_.clear(); }

void CpuBackend::run_submit() {}

std::vector<KernelTime> CpuBackend::run_wait() { return std::move(times_); }

void CpuBackend::run_abort_frame() noexcept { times_.clear(); }

void CpuBackend::run_depth_quantize(const Buffer& depth, Buffer& bins, const DepthQuantizeParams& p) {
  timed("depth_quantize", [&] {
    cpu::depth_quantize(host(depth).as<float>().first(p.pixels), p.binning,
                        host(bins).as<uint8_t>().first(depth_bins_bytes(p.pixels)), &pool_);
  });
}

void CpuBackend::run_integral_histogram(const Buffer& bins, Buffer& integral, const IntegralHistogramShape& shape) {
  timed("integral_histogram", [&] {
    cpu::integral_histogram(host(bins).as<uint8_t>(), shape, host(integral).as<uint32_t>().first(shape.words()), &pool_);
  });
}

void CpuBackend::run_rect_histogram(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& rects,
                                    int count, Buffer& counts) {
  timed("rect_histogram", [&] {
    cpu::rect_histogram(host(integral).as<uint32_t>().first(shape.words()), shape,
                        host(rects).as<PixelRect>().first(count), host(counts).as<uint32_t>(), &pool_);
  });
}

void CpuBackend::run_rdsf_score(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& windows,
                                const Buffer& weak, const rdsf::ScoreParams& p, Buffer& scores) {
  timed("rdsf_score", [&] {
    cpu::rdsf_score(host(integral).as<uint32_t>().first(shape.words()), shape,
                    host(windows).as<rdsf::WindowCells>().first(p.windows), host(weak).as<uint32_t>(), p,
                    host(scores).as<rdsf::WindowScore>().first(p.windows), &pool_);
  });
}

void CpuBackend::run_copy_buffer(const Buffer& src, Buffer& dst, size_t bytes) {
  timed("copy_buffer", [&] {
    std::byte* to = host(dst).data();
    const std::byte* from = host(src).data();
    if (to == from) return;
    // Chunks of at least 1 MiB; distinct buffers never overlap, so the chunks are independent.
    pool_.parallel_for(bytes, size_t{1} << 20, [&](size_t b, size_t e) { std::memcpy(to + b, from + b, e - b); });
  });
}

}  // namespace vkp
