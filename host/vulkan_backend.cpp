#include "host/vulkan_backend.h"

#include <algorithm>
#include <cstring>
#include <span>

#include "engine/core/error.h"
#include "host/vulkan/buffer.h"
#include "host/vulkan/command_recorder.h"
#include "host/vulkan/compute_pipeline.h"
#include "host/vulkan/device.h"
#include "host/vulkan/instance.h"
#include "host/vulkan/memory_allocator.h"
#include "host/vulkan/pipeline_cache.h"
#include "host/vulkan_backend_support.h"
#include "engine/rdsf/rdsf_rectangles.h"

namespace vkp {

using vk_internal::dev;

namespace {

// The shaders' push-constant blocks, each starting with {base, count}; a pipeline is made only
// when its struct's size is the one the shader's SPIR-V declares (vk::check_pipeline_desc).
struct QuantizePush {
  uint32_t base, count, pixels, bins;
  float inv_bin_m;
};
struct LatticePush {  // an integral histogram's shape (IntegralHistogramShape)
  uint32_t base, count, width, height, bins, step;
};
struct RdsfPush {
  uint32_t base, count, width, height, bins, weak, lut_bins, occlusion, step;
};
struct CopyPush {
  uint32_t base, count, vec4s;
};

// 256 fills a GPU's schedulers (warps of 32, wavefronts of 64); lavapipe does as well with 64.
uint32_t default_local_size(const vk::Device& d) {
  const uint32_t want = d.info().properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ? 64 : 256;
  return std::min({want, d.limits().maxComputeWorkGroupSize[0], d.limits().maxComputeWorkGroupInvocations});
}

}  // namespace

std::filesystem::path pipeline_cache_file(const VulkanOptions& options, const vk::PhysicalDeviceInfo& device) {
  if (!options.use_pipeline_cache) return {};
  return options.pipeline_cache_path.empty() ? vk::PipelineCache::default_path(device) : options.pipeline_cache_path;
}

VulkanBackend::VulkanBackend(const VulkanOptions& options) : rdsf_shared_lattice_(options.rdsf_shared_lattice) {
  instance_ = std::make_unique<vk::Instance>(vk::InstanceOptions{options.validation, true});
  auto devices = vk::describe_devices(*instance_);
  const size_t chosen = vk::choose_device(devices, options.device_index);
  device_ = std::make_unique<vk::Device>(*instance_, devices[chosen]);
  staging_ = options.force_staging || !device_->unified_memory();
  allocator_ = std::make_unique<vk::MemoryAllocator>(*device_, !staging_);
  cache_ = std::make_unique<vk::PipelineCache>(*device_, pipeline_cache_file(options, device_->info()));
  recorder_ = std::make_unique<vk::CommandRecorder>(*device_);
  local_size_ = options.local_size ? options.local_size : default_local_size(*device_);
  const uint32_t max_local =
      std::min(device_->limits().maxComputeWorkGroupSize[0], device_->limits().maxComputeWorkGroupInvocations);
  require(local_size_ >= 1 && local_size_ <= max_local,
          "Vulkan: work-group size " + std::to_string(local_size_) + " outside 1.." + std::to_string(max_local) +
              " on " + device_->info().name() + " (VulkanOptions::local_size, VKPEOPLE_LOCAL_SIZE)");
}

VulkanBackend::~VulkanBackend() {
  // Order matters: everything made from the device goes before it, the device before the instance.
  recorder_.reset();
  rdsf_rects_.reset();
  pipelines_.clear();
  cache_.reset();
  allocator_.reset();
  device_.reset();
  instance_.reset();
}

DeviceInfo VulkanBackend::device() const {
  const auto& info = device_->info();
  std::string description = "vulkan: " + info.name();
  if (!info.driver_name.empty()) description += " (" + info.driver_name + " " + info.driver_info + ")";
  return {info.name(), description};
}

BackendUsage VulkanBackend::usage() const {
  return {0, 0, device_->live_objects(), static_cast<int64_t>(cache_->data_bytes())};
}

std::unique_ptr<Buffer> VulkanBackend::create_buffer(size_t bytes) {
  return std::make_unique<vk::DeviceBuffer>(*device_, *allocator_, bytes, vk::MemoryUse::Device);
}

void VulkanBackend::run_upload(Buffer& dst, const void* src, size_t bytes, size_t offset) {
  const auto& d = dev(dst);
  // Writing mapped memory directly would also change what commands recorded earlier in this
  // submission see; once anything is recorded, the upload becomes a recorded copy instead.
  if (d.mapped() != nullptr && !recorder_->has_work()) {
    std::memcpy(d.mapped() + offset, src, bytes);
    return;
  }
  auto staging = std::make_unique<vk::DeviceBuffer>(*device_, *allocator_, bytes, vk::MemoryUse::Host);
  std::memcpy(staging->mapped(), src, bytes);
  recorder_->copy(*staging, 0, d, offset, bytes);  // runs with the next submission
  recorder_->keep_until_done(std::move(staging));
}

void VulkanBackend::run_download(const Buffer& src, void* dst, size_t bytes, size_t offset) {
  recorder_->submit_and_wait();  // pending uploads (none when the frame was submitted)
  const auto& s = dev(src);
  if (s.mapped() != nullptr) {
    std::memcpy(dst, s.mapped() + offset, bytes);
    return;
  }
  vk::DeviceBuffer staging(*device_, *allocator_, bytes, vk::MemoryUse::Host);
  recorder_->copy(s, offset, staging, 0, bytes);
  recorder_->submit_and_wait();
  std::memcpy(dst, staging.mapped(), bytes);
}

void VulkanBackend::run_begin_frame() {}

void VulkanBackend::run_submit() { recorder_->submit(); }

std::vector<KernelTime> VulkanBackend::run_wait() { return recorder_->wait(); }

void VulkanBackend::run_abort_frame() noexcept { recorder_->abort(); }

void VulkanBackend::dispatch_bytes(ShaderId shader, std::span<const vk::Binding> bindings,
                                   std::span<const std::byte> push, uint32_t invocations,
                                   std::vector<uint32_t> specialization) {
  const vk::PipelineDesc desc{shader, static_cast<uint32_t>(bindings.size()), static_cast<uint32_t>(push.size()),
                              std::move(specialization)};
  recorder_->dispatch(pipeline(desc), bindings, push, invocations);
}

const vk::ComputePipeline& VulkanBackend::pipeline(const vk::PipelineDesc& desc) {
  auto& slot = pipelines_[desc];
  if (!slot) slot = std::make_unique<vk::ComputePipeline>(*device_, cache_->handle(), desc, local_size_);
  return *slot;
}

const vk::DeviceBuffer& VulkanBackend::constants(const void* data, size_t bytes) {
  auto buf = std::make_unique<vk::DeviceBuffer>(*device_, *allocator_, bytes, vk::MemoryUse::Host);
  std::memcpy(buf->mapped(), data, bytes);
  const vk::DeviceBuffer& ref = *buf;
  recorder_->keep_until_done(std::move(buf));
  return ref;
}

void VulkanBackend::run_depth_quantize(const Buffer& depth, Buffer& bins, const DepthQuantizeParams& p) {
  const std::vector<float> edges = p.binning.edges();
  const vk::DeviceBuffer& edge_buf = constants(edges.data(), edges.size() * sizeof(float));
  const QuantizePush push{0, static_cast<uint32_t>(depth_bins_bytes(p.pixels) / 4), static_cast<uint32_t>(p.pixels),
                          static_cast<uint32_t>(p.binning.bins), 1.0f / p.binning.bin_m};
  const vk::Binding b[] = {{&dev(depth), vk::Access::Read}, {&dev(bins), vk::Access::Write},
                           {&edge_buf, vk::Access::Read}};
  dispatch(ShaderId::depth_quantize, b, push);
}

void VulkanBackend::run_integral_histogram(const Buffer& bins, Buffer& integral, const IntegralHistogramShape& s) {
  const auto w = static_cast<uint32_t>(s.width), h = static_cast<uint32_t>(s.height), nb = static_cast<uint32_t>(s.bins);
  const auto step = static_cast<uint32_t>(s.step);
  const auto lw = static_cast<uint32_t>(s.lattice_width()), lh = static_cast<uint32_t>(s.lattice_height());
  const LatticePush rows{0, (lh + 1) * nb, w, h, nb, step};
  const vk::Binding rb[] = {{&dev(bins), vk::Access::Read}, {&dev(integral), vk::Access::Write}};
  dispatch(ShaderId::integral_histogram_rows, rb, rows);
  const LatticePush cols{0, (lw + 1) * nb, w, h, nb, step};
  const vk::Binding cb[] = {{&dev(integral), vk::Access::ReadWrite}};
  dispatch(ShaderId::integral_histogram_cols, cb, cols);
}

void VulkanBackend::run_rect_histogram(const Buffer& integral, const IntegralHistogramShape& s, const Buffer& rects,
                                       int count, Buffer& counts) {
  const LatticePush push{0, static_cast<uint32_t>(count) * static_cast<uint32_t>(s.bins), static_cast<uint32_t>(s.width),
                         static_cast<uint32_t>(s.height), static_cast<uint32_t>(s.bins), static_cast<uint32_t>(s.step)};
  const vk::Binding b[] = {{&dev(integral), vk::Access::Read}, {&dev(rects), vk::Access::Read},
                           {&dev(counts), vk::Access::Write}};
  dispatch(ShaderId::rect_histogram, b, push);
}

void VulkanBackend::run_rdsf_score(const Buffer& integral, const IntegralHistogramShape& s, const Buffer& windows,
                                   const Buffer& weak, const rdsf::ScoreParams& p, Buffer& scores) {
  if (!rdsf_rects_) {
    std::vector<uint32_t> rects;
    for (const auto& r : rdsf::rectangles()) rects.push_back(r.cx | (r.cy << 8) | (r.s << 16));
    rdsf_rects_ = create_buffer(rects.size() * sizeof(uint32_t));
    run_upload(*rdsf_rects_, rects.data(), rects.size() * sizeof(uint32_t), 0);
  }
  const vk::DeviceBuffer& rect_buf = dev(*rdsf_rects_);
  // An empty model still needs a bound buffer: one word that the shader never reads.
  const uint32_t none = 0;
  const vk::DeviceBuffer& weak_buf = p.weak > 0 ? dev(weak) : constants(&none, sizeof none);
  const RdsfPush push{0,
                      static_cast<uint32_t>(p.windows) * local_size_,
                      static_cast<uint32_t>(s.width),
                      static_cast<uint32_t>(s.height),
                      static_cast<uint32_t>(s.bins),
                      static_cast<uint32_t>(p.weak),
                      static_cast<uint32_t>(p.lut_bins),
                      p.occlusion ? 1u : 0u,
                      static_cast<uint32_t>(s.step)};
  const vk::Binding b[] = {{&dev(integral), vk::Access::Read}, {&dev(windows), vk::Access::Read},
                           {&weak_buf, vk::Access::Read},      {&rect_buf, vk::Access::Read},
                           {&dev(scores), vk::Access::Write}};
  // The window's corner lattice goes to shared memory when it fits beside the block's partial sums
  // (specialisation constants 1 and 2; shaders/rdsf_score.comp).
  const uint32_t lattice_words = static_cast<uint32_t>((rdsf::kCellsX + 1) * (rdsf::kCellsY + 1) * s.bins);
  const bool lattice =
      rdsf_shared_lattice_ &&
      (lattice_words + local_size_ + 4) * sizeof(uint32_t) <= device_->limits().maxComputeSharedMemorySize;
  dispatch(ShaderId::rdsf_score, b, push, {lattice ? 1u : 0u, lattice ? lattice_words : 1u});
}

void VulkanBackend::run_copy_buffer(const Buffer& src, Buffer& dst, size_t bytes) {
  const auto vec4s = static_cast<uint32_t>(bytes / 16);
  const CopyPush push{0, vec4s + static_cast<uint32_t>(bytes % 16) / 4, vec4s};
  const vk::Binding b[] = {{&dev(src), vk::Access::Read}, {&dev(dst), vk::Access::Write},
                           {&dev(src), vk::Access::Read}, {&dev(dst), vk::Access::Write}};
  dispatch(ShaderId::copy_buffer, b, push);
}

}  // namespace vkp
