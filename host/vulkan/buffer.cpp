#include "host/vulkan/buffer.h"

#include <algorithm>
#include <string>

#include "host/vulkan/vk_check.h"

namespace vkp::vk {

DeviceBuffer::DeviceBuffer(const Device& device, MemoryAllocator& allocator, size_t bytes, MemoryUse use)
    : device_(device), allocator_(allocator), bytes_(bytes) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = std::max<size_t>(bytes, 4);  // Vulkan forbids empty buffers
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  check(vkCreateBuffer(device.handle(), &info, nullptr, &buffer_), "vkCreateBuffer of " + std::to_string(bytes) + " bytes");
  device.count_created();
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device.handle(), buffer_, &req);
  try {
    allocation_ = allocator.allocate(req, use);
    check(vkBindBufferMemory(device.handle(), buffer_, allocation_.memory, allocation_.offset), "vkBindBufferMemory");
  } catch (...) {
    allocator.release(allocation_);
    device.count_destroyed(buffer_);
    vkDestroyBuffer(device.handle(), buffer_, nullptr);
    throw;
  }
}

DeviceBuffer::~DeviceBuffer() {
  device_.count_destroyed(buffer_);
  vkDestroyBuffer(device_.handle(), buffer_, nullptr);
  allocator_.release(allocation_);
}

}  // namespace vkp::vk
