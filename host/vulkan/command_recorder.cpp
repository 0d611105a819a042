#include "host/vulkan/command_recorder.h"

#include <algorithm>
#include <cstring>

#include "engine/core/error.h"
#include "host/vulkan/fault_injection.h"
#include "host/vulkan/vk_check.h"

namespace vkp::vk {

namespace {
constexpr uint32_t kMaxKernelsTimed = 1024;
constexpr uint32_t kSetsPerPool = 256;
constexpr uint32_t kBuffersPerPool = kSetsPerPool * 8;
}  // namespace

CommandRecorder::CommandRecorder(const Device& device) : device_(device), timestamps_(device, kMaxKernelsTimed) {
  try {
    create();
  } catch (...) {
    destroy();
    throw;
  }
}

void CommandRecorder::create() {
  const Device& device = device_;
  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = device.queue_family();
  check(vkCreateCommandPool(device.handle(), &pool, nullptr, &pool_), "vkCreateCommandPool");
  device.count_created();
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  check(vkAllocateCommandBuffers(device.handle(), &alloc, &cmd_), "vkAllocateCommandBuffers");
  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  check(vkCreateFence(device.handle(), &fence, nullptr, &fence_), "vkCreateFence");
  device.count_created();
}

CommandRecorder::~CommandRecorder() { destroy(); }

void CommandRecorder::destroy() {
  const VkDevice dev = device_.handle();
  if (recording_) vkEndCommandBuffer(cmd_);
  vkDeviceWaitIdle(dev);
  keep_alive_.clear();
  for (VkDescriptorPool p : descriptor_pools_) {
    device_.count_destroyed(p);
    vkDestroyDescriptorPool(dev, p, nullptr);
  }
  device_.count_destroyed(fence_);
  vkDestroyFence(dev, fence_, nullptr);
  device_.count_destroyed(pool_);
  vkDestroyCommandPool(dev, pool_, nullptr);
}

void CommandRecorder::open() {
  if (recording_) return;
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(cmd_, &begin), "vkBeginCommandBuffer");
  timestamps_.begin(cmd_);
  recording_ = true;
}

void CommandRecorder::track(std::span<const Binding> bindings) {
  bool hazard = false;
  for (const Binding& b : bindings) {
    const VkBuffer h = b.buffer->handle();
    const bool writes = b.access != Access::Read;
    if (written_.count(h) || (writes && read_.count(h))) hazard = true;
  }
  if (hazard) {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                            VK_ACCESS_TRANSFER_WRITE_BIT;
    const VkPipelineStageFlags stages = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
    vkCmdPipelineBarrier(cmd_, stages, stages, 0, 1, &barrier, 0, nullptr, 0, nullptr);
    written_.clear();
    read_.clear();
    ++barriers_;
  }
  for (const Binding& b : bindings) {
    if (b.access != Access::Read) written_.insert(b.buffer->handle());
    if (b.access != Access::Write) read_.insert(b.buffer->handle());
  }
}

VkDescriptorSet CommandRecorder::allocate_set(VkDescriptorSetLayout layout) {
  for (;; ++current_pool_) {
    if (current_pool_ == descriptor_pools_.size()) {
      const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kBuffersPerPool};
      VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
      info.maxSets = kSetsPerPool;
      info.poolSizeCount = 1;
      info.pPoolSizes = &size;
      VkDescriptorPool pool;
      check(vkCreateDescriptorPool(device_.handle(), &info, nullptr, &pool), "vkCreateDescriptorPool");
      device_.count_created();
      descriptor_pools_.push_back(pool);
    }
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = descriptor_pools_[current_pool_];
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout;
    VkDescriptorSet set;
    const VkResult r = vkAllocateDescriptorSets(device_.handle(), &alloc, &set);
    if (r == VK_SUCCESS) return set;
    if (r != VK_ERROR_OUT_OF_POOL_MEMORY && r != VK_ERROR_FRAGMENTED_POOL) check(r, "vkAllocateDescriptorSets");
  }
}

void CommandRecorder::dispatch(const ComputePipeline& pipeline, std::span<const Binding> bindings,
                               std::span<const std::byte> push, uint32_t invocations) {
  // The pipeline's shader says what it reads: as many buffers as it binds, a push block of its size.
  const ShaderInterface& shader = pipeline.shader_interface();
  const std::string label(shader_name(pipeline.desc().shader));
  require(bindings.size() == shader.storage_buffers.size(),
          "dispatch " + label + ": shader " + label + " binds " + std::to_string(shader.storage_buffers.size()) +
              " storage buffers, got " + std::to_string(bindings.size()));
  require(push.size() == shader.push_constant_bytes,
          "dispatch " + label + ": shader " + label + "'s push-constant block is " +
              std::to_string(shader.push_constant_bytes) + " bytes, got " + std::to_string(push.size()));
  for (const Binding& b : bindings)
    require(b.buffer->size() <= device_.limits().maxStorageBufferRange,
            "dispatch " + label + ": a " + std::to_string(b.buffer->size() >> 20) + " MiB buffer exceeds " +
                device_.info().name() + "'s maxStorageBufferRange of " +
                std::to_string(device_.limits().maxStorageBufferRange >> 20) + " MiB");
  open();
  track(bindings);

  const VkDescriptorSet set = allocate_set(pipeline.set_layout());
  std::vector<VkDescriptorBufferInfo> infos(bindings.size());
  std::vector<VkWriteDescriptorSet> writes(bindings.size());
  for (size_t i = 0; i < bindings.size(); ++i) {
    infos[i] = {bindings[i].buffer->handle(), 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = static_cast<uint32_t>(i);
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device_.handle(), static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
  vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
  vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0, nullptr);

  std::vector<std::byte> constants(push.begin(), push.end());
  const uint64_t local = pipeline.local_size();
  const uint64_t groups = (static_cast<uint64_t>(invocations) + local - 1) / local;
  const uint64_t max_groups = max_groups_override_ ? max_groups_override_ : device_.limits().maxComputeWorkGroupCount[0];
  for (uint64_t first = 0; first < groups; first += max_groups) {
    const uint32_t base = static_cast<uint32_t>(first * local);
    std::memcpy(constants.data(), &base, sizeof base);
    vkCmdPushConstants(cmd_, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       static_cast<uint32_t>(constants.size()), constants.data());
    vkCmdDispatch(cmd_, static_cast<uint32_t>(std::min(max_groups, groups - first)), 1, 1);
  }
  timestamps_.mark(cmd_, label);
}

void CommandRecorder::copy(const DeviceBuffer& src, size_t src_offset, const DeviceBuffer& dst, size_t dst_offset,
                           size_t bytes) {
  if (bytes == 0) return;
  open();
  const Binding b[] = {{&src, Access::Read}, {&dst, Access::Write}};
  track(b);
  const VkBufferCopy region{src_offset, dst_offset, bytes};
  vkCmdCopyBuffer(cmd_, src.handle(), dst.handle(), 1, &region);
}

void CommandRecorder::keep_until_done(std::unique_ptr<DeviceBuffer> buffer) { keep_alive_.push_back(std::move(buffer)); }

void CommandRecorder::submit() {
  if (in_flight_) wait();
  if (!recording_) return;
  // Make every device write visible to the host reads that follow the fence.
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0, nullptr, 0, nullptr);
  recording_ = false;
  written_.clear();
  read_.clear();
  try {
    check(vkEndCommandBuffer(cmd_), "vkEndCommandBuffer");
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    const std::optional<VkResult> fault = injected_fault("vkQueueSubmit");
    check(fault ? *fault : vkQueueSubmit(device_.queue(), 1, &submit, fence_), "vkQueueSubmit");
  } catch (...) {
    reset();
    throw;
  }
  in_flight_ = true;
}

std::vector<KernelTime> CommandRecorder::wait() {
  if (!in_flight_) return {};
  in_flight_ = false;
  VkResult waited = vkWaitForFences(device_.handle(), 1, &fence_, VK_TRUE, UINT64_MAX);
  if (const std::optional<VkResult> fault = injected_fault("vkWaitForFences"); fault && waited == VK_SUCCESS) waited = *fault;
  vkResetFences(device_.handle(), 1, &fence_);  // even on failure: the next submit needs an unsignalled fence
  if (waited != VK_SUCCESS) {
    reset();
    check(waited, "vkWaitForFences");
  }
  std::vector<KernelTime> times = timestamps_.collect();
  reset();
  return times;
}

void CommandRecorder::abort() noexcept {
  if (in_flight_) {
    // The abandoned frame is not the one in flight; let that one finish before reusing its buffers.
    vkWaitForFences(device_.handle(), 1, &fence_, VK_TRUE, UINT64_MAX);
    vkResetFences(device_.handle(), 1, &fence_);
    in_flight_ = false;
  }
  if (recording_) {
    vkEndCommandBuffer(cmd_);
    recording_ = false;
  }
  written_.clear();
  read_.clear();
  reset();
}

void CommandRecorder::reset() noexcept {
  vkResetCommandBuffer(cmd_, 0);
  for (VkDescriptorPool p : descriptor_pools_) vkResetDescriptorPool(device_.handle(), p, 0);
  current_pool_ = 0;
  keep_alive_.clear();
}

}  // namespace vkp::vk
