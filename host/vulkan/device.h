// Physical-device discovery and choice, and the logical device with its one compute queue.
#pragma once
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "host/vulkan/instance.h"

namespace vkp::vk {

struct PhysicalDeviceInfo {
  VkPhysicalDevice handle = VK_NULL_HANDLE;
  int index = 0;  // position in vkEnumeratePhysicalDevices, what --device N names
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  uint32_t subgroup_size = 0;  // reported, never assumed (lavapipe: 4 or 8 by CPU)
  std::string driver_name;     // empty when the device predates VK_KHR_driver_properties
  std::string driver_info;
  std::optional<uint32_t> compute_family;
  uint32_t timestamp_valid_bits = 0;  // of the compute family; 0 = no timestamps

  std::string name() const { return properties.deviceName; }
  const char* type_name() const;
  std::string api_version() const;
};

std::vector<PhysicalDeviceInfo> describe_devices(const Instance& instance);

// Index into `devices` of the device to use: `requested` (VulkanOptions::device_index)
// when given, else the best with a compute queue: discrete > integrated > virtual > CPU.
// Throws Error when no device qualifies or the requested one does not exist or cannot compute.
size_t choose_device(const std::vector<PhysicalDeviceInfo>& devices, std::optional<int> requested);

class Device {
 public:
  Device(const Instance& instance, PhysicalDeviceInfo info);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkDevice handle() const { return device_; }
  VkPhysicalDevice physical() const { return info_.handle; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return *info_.compute_family; }
  const PhysicalDeviceInfo& info() const { return info_; }
  const VkPhysicalDeviceLimits& limits() const { return info_.properties.limits; }
  // Memory the host can map is as fast as device memory (lavapipe, integrated GPUs).
  bool unified_memory() const;

  // Live objects that the runtime's wrappers made on this device (buffers, memory blocks,
  // pipelines and their layouts, pools, fences, query pools, caches): a long run checks that
  // they stop growing after its warm-up.
  int64_t live_objects() const { return live_objects_.load(); }
  void count_created() const { ++live_objects_; }
  template <class Handle>
  void count_destroyed(Handle h) const {
    if (h != VK_NULL_HANDLE) --live_objects_;
  }

 private:
  PhysicalDeviceInfo info_;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  mutable std::atomic<int64_t> live_objects_{0};
};

}  // namespace vkp::vk
