// Device timestamps around each dispatch of a submission, turned into per-kernel milliseconds.
#pragma once
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/kernels/backend.h"
#include "host/vulkan/device.h"

namespace vkp::vk {

class TimestampQueries {
 public:
  TimestampQueries(const Device& device, uint32_t max_kernels);
  ~TimestampQueries();
  TimestampQueries(const TimestampQueries&) = delete;
  TimestampQueries& operator=(const TimestampQueries&) = delete;

  bool supported() const { return pool_ != VK_NULL_HANDLE; }
  // At the start of a command buffer: resets the pool and writes the first stamp.
  void begin(VkCommandBuffer cmd);
  // After a kernel's commands: stamps its end (and so the next kernel's start).
  void mark(VkCommandBuffer cmd, const std::string& kernel);
  // After the submission's fence: each kernel's time since the previous stamp.
  std::vector<KernelTime> collect();

 private:
  const Device& device_;
  VkQueryPool pool_ = VK_NULL_HANDLE;
  uint32_t capacity_ = 0;
  double ns_per_tick_ = 1.0;
  uint64_t mask_ = ~0ull;
  std::vector<std::string> labels_;
  std::vector<std::string> unstamped_;  // kernels recorded past capacity: reported without a time
};

}  // namespace vkp::vk
