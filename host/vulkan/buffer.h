// A storage buffer and its memory: what a vkp::Buffer is on the Vulkan backend.
#pragma once
#include <cstddef>

#include <vulkan/vulkan.h>

#include "engine/kernels/backend.h"
#include "host/vulkan/memory_allocator.h"

namespace vkp::vk {

class DeviceBuffer final : public vkp::Buffer {
 public:
  DeviceBuffer(const Device& device, MemoryAllocator& allocator, size_t bytes, MemoryUse use);
  ~DeviceBuffer() override;
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;

  size_t size() const override { return bytes_; }
  VkBuffer handle() const { return buffer_; }
  // Host pointer to the buffer's bytes when its memory is host-visible, else nullptr.
  std::byte* mapped() const { return static_cast<std::byte*>(allocation_.mapped); }

 private:
  const Device& device_;
  MemoryAllocator& allocator_;
  size_t bytes_;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  Allocation allocation_;
};

}  // namespace vkp::vk
