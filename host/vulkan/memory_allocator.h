// A small sub-allocator: device memory comes in 64 MiB blocks per memory type (drivers limit
// the number of allocations, and vkAllocateMemory is slow), carved first-fit with a free list
// that merges neighbours. Requests above a quarter block get a block of their own.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "host/vulkan/device.h"

namespace vkp::vk {

enum class MemoryUse {
  Device,  // kernels read and write it; mapped too where memory is unified
  Host,    // staging for uploads and readbacks: mapped, coherent, cached if possible
};

struct Allocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host pointer to offset, or nullptr if not host-visible
  uint32_t block = 0;
};

class MemoryAllocator {
 public:
  // unified: put Use::Device in host-visible memory when a device-local type is host-visible.
  MemoryAllocator(const Device& device, bool unified);
  ~MemoryAllocator();
  MemoryAllocator(const MemoryAllocator&) = delete;
  MemoryAllocator& operator=(const MemoryAllocator&) = delete;

  Allocation allocate(const VkMemoryRequirements& req, MemoryUse use);
  void release(const Allocation& a);

  // Bytes handed out and bytes held in blocks, for `vkpeople info` and leak checks in tests.
  VkDeviceSize bytes_in_use() const { return in_use_; }
  VkDeviceSize bytes_reserved() const;

 private:
  struct Block {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    uint32_t type = 0;
    bool dedicated = false;
    bool host_use = false;  // staging blocks; device blocks are mapped only on unified memory
    void* mapped = nullptr;
    std::map<VkDeviceSize, VkDeviceSize> free;  // offset -> size, non-adjacent ranges
  };

  uint32_t choose_type(uint32_t type_bits, MemoryUse use) const;
  uint32_t new_block(uint32_t type, VkDeviceSize size, bool dedicated, bool host_use);
  static bool carve(Block& b, VkDeviceSize size, VkDeviceSize alignment, VkDeviceSize& offset);

  const Device& device_;
  bool unified_;
  std::vector<std::unique_ptr<Block>> blocks_;  // index = Allocation::block; null once freed
  VkDeviceSize in_use_ = 0;
};

}  // namespace vkp::vk
