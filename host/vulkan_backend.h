// The Vulkan backend: the kernels of engine/kernels/backend.h as the compute shaders of shaders/.
#pragma once
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <vkpeople/backend.hpp>

#include "engine/kernels/backend.h"

namespace vkp {
enum class ShaderId : uint32_t;  // shaders/shader_registry.h, generated
}  // namespace vkp

namespace vkp::vk {
class Instance;
class Device;
class MemoryAllocator;
class PipelineCache;
class ComputePipeline;
class CommandRecorder;
class DeviceBuffer;
struct PipelineDesc;
struct Binding;
struct PhysicalDeviceInfo;
}  // namespace vkp::vk

namespace vkp {

class VulkanBackend final : public Backend {
 public:
  // Takes the options as they are: the environment counts only where the caller passes
  // vulkan_options_from_environment(...) (host/vulkan_options.cpp).
  explicit VulkanBackend(const VulkanOptions& options = {});
  ~VulkanBackend() override;

  DeviceInfo device() const override;
  BackendUsage usage() const override;
  std::unique_ptr<Buffer> create_buffer(size_t bytes) override;

  // The runtime underneath, for `vkpeople info`, benchmarks and tests.
  vk::Instance& instance() { return *instance_; }
  vk::Device& vk_device() { return *device_; }
  vk::CommandRecorder& recorder() { return *recorder_; }
  vk::PipelineCache& pipeline_cache() { return *cache_; }
  bool staging() const { return staging_; }
  uint32_t local_size() const { return local_size_; }

 protected:
  void run_upload(Buffer& dst, const void* src, size_t bytes, size_t offset) override;
  void run_download(const Buffer& src, void* dst, size_t bytes, size_t offset) override;
  void run_begin_frame() override;
  void run_submit() override;
  std::vector<KernelTime> run_wait() override;
  void run_abort_frame() noexcept override;
  VKP_KERNELS(VKP_KERNEL_RUN_OVERRIDE)

 private:
  // Records `shader` over push.count invocations with bindings[i] at binding i; its pipeline is
  // the one for this many bindings, sizeof(Push) and these specialisation constants (constant_id
  // 1, 2, ...). Defined in host/vulkan_backend_support.h.
  template <class Push>
  void dispatch(ShaderId shader, std::span<const vk::Binding> bindings, const Push& push,
                std::vector<uint32_t> specialization = {});
  void dispatch_bytes(ShaderId shader, std::span<const vk::Binding> bindings, std::span<const std::byte> push,
                      uint32_t invocations, std::vector<uint32_t> specialization);
  const vk::ComputePipeline& pipeline(const vk::PipelineDesc& desc);
  // A host-visible buffer holding `bytes` of `data`, alive until the frame completes.
  const vk::DeviceBuffer& constants(const void* data, size_t bytes);

  std::unique_ptr<vk::Instance> instance_;
  std::unique_ptr<vk::Device> device_;
  std::unique_ptr<vk::MemoryAllocator> allocator_;
  std::unique_ptr<vk::PipelineCache> cache_;
  std::unique_ptr<vk::CommandRecorder> recorder_;
  std::map<vk::PipelineDesc, std::unique_ptr<vk::ComputePipeline>> pipelines_;
  std::unique_ptr<Buffer> rdsf_rects_;  // the 492 rectangles as rdsf_score reads them, made once
  bool staging_ = false;
  uint32_t local_size_ = 64;
  bool rdsf_shared_lattice_ = true;
};

// The pipeline-cache file `options` ask for on `device`; empty when there is to be none.
std::filesystem::path pipeline_cache_file(const VulkanOptions& options, const vk::PhysicalDeviceInfo& device);

}  // namespace vkp
