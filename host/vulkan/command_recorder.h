// Records one submission's worth of copies and dispatches, inserting a barrier exactly where a
// command touches a buffer that an earlier command of the same submission wrote (or writes one
// that an earlier command read), and splitting dispatches past maxComputeWorkGroupCount.
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <unordered_set>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/kernels/backend.h"
#include "host/vulkan/buffer.h"
#include "host/vulkan/compute_pipeline.h"
#include "host/vulkan/device.h"
#include "host/vulkan/timestamp_queries.h"

namespace vkp::vk {

enum class Access { Read, Write, ReadWrite };

struct Binding {
  const DeviceBuffer* buffer;
  Access access;
};

class CommandRecorder {
 public:
  explicit CommandRecorder(const Device& device);
  ~CommandRecorder();
  CommandRecorder(const CommandRecorder&) = delete;
  CommandRecorder& operator=(const CommandRecorder&) = delete;

  // bindings[i] goes to binding i; push starts with the 8-byte {base, count} header, whose
  // `count` the caller fills and whose `base` this sets per split dispatch. Timed under the
  // shader's name.
  void dispatch(const ComputePipeline& pipeline, std::span<const Binding> bindings, std::span<const std::byte> push,
                uint32_t invocations);
  void copy(const DeviceBuffer& src, size_t src_offset, const DeviceBuffer& dst, size_t dst_offset, size_t bytes);
  // Keeps a staging buffer alive until the submission that uses it has finished.
  void keep_until_done(std::unique_ptr<DeviceBuffer> buffer);

  bool has_work() const { return recording_; }
  // Ends and submits what was recorded (no-op when nothing was); wait() then blocks on the
  // fence and returns the per-kernel device times. submit() while a submission is still
  // unwaited waits for it first.
  void submit();
  std::vector<KernelTime> wait();
  std::vector<KernelTime> submit_and_wait() {
    submit();
    return wait();
  }
  // Drops what was recorded since the last submit (the frame was abandoned); never throws.
  void abort() noexcept;

  // For tests: split dispatches at this many work groups instead of the device limit.
  void set_max_groups_for_testing(uint32_t groups) { max_groups_override_ = groups; }
  uint64_t barriers_recorded() const { return barriers_; }

 private:
  void create();
  void destroy();  // safe on a partly created recorder: vkDestroy* ignore null handles
  void open();
  void reset() noexcept;  // command buffer, descriptor pools and staging buffers back to empty
  void track(std::span<const Binding> bindings);
  VkDescriptorSet allocate_set(VkDescriptorSetLayout layout);

  const Device& device_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorPool> descriptor_pools_;
  size_t current_pool_ = 0;
  TimestampQueries timestamps_;
  bool recording_ = false;
  bool in_flight_ = false;  // submitted, fence not yet waited on
  std::unordered_set<VkBuffer> written_, read_;  // since the last barrier
  std::vector<std::unique_ptr<DeviceBuffer>> keep_alive_;
  uint32_t max_groups_override_ = 0;
  uint64_t barriers_ = 0;
};

}  // namespace vkp::vk
