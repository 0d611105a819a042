#include "host/vulkan/memory_allocator.h"

#include <string>

#include "engine/core/error.h"
#include "host/vulkan/fault_injection.h"
#include "host/vulkan/vk_check.h"

namespace vkp::vk {

namespace {
constexpr VkDeviceSize kBlockSize = 64ull << 20;
constexpr VkMemoryPropertyFlags kMappable = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

VkDeviceSize align_up(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }
}  // namespace

MemoryAllocator::MemoryAllocator(const Device& device, bool unified) : device_(device), unified_(unified) {}

MemoryAllocator::~MemoryAllocator() {
  for (auto& b : blocks_) {
    if (!b) continue;
    if (b->mapped) vkUnmapMemory(device_.handle(), b->memory);
    device_.count_destroyed(b->memory);
    vkFreeMemory(device_.handle(), b->memory, nullptr);
  }
}

uint32_t MemoryAllocator::choose_type(uint32_t type_bits, MemoryUse use) const {
  const auto& mem = device_.info().memory;
  // Most wanted first; the first list whose flags some allowed type has wins.
  std::vector<VkMemoryPropertyFlags> wanted;
  if (use == MemoryUse::Host) {
    wanted = {kMappable | VK_MEMORY_PROPERTY_HOST_CACHED_BIT, kMappable};
  } else if (unified_) {
    wanted = {kMappable | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT};
  } else {
    wanted = {VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0};
  }
  for (VkMemoryPropertyFlags flags : wanted)
    for (uint32_t i = 0; i < mem.memoryTypeCount; ++i)
      if ((type_bits & (1u << i)) && (mem.memoryTypes[i].propertyFlags & flags) == flags) return i;
  throw Error("Vulkan: no memory type fits a buffer on " + device_.info().name());
}

uint32_t MemoryAllocator::new_block(uint32_t type, VkDeviceSize size, bool dedicated, bool host_use) {
  const auto& mem = device_.info().memory;
  const VkDeviceSize heap = mem.memoryHeaps[mem.memoryTypes[type].heapIndex].size;
  require(size <= heap, "Vulkan: " + std::to_string(size >> 20) + " MiB do not fit the device's " +
                            std::to_string(heap >> 20) + " MiB memory heap on " + device_.info().name(),
          ErrorCode::OutOfDeviceMemory);
  auto b = std::make_unique<Block>();
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = size;
  info.memoryTypeIndex = type;
  const std::optional<VkResult> fault = injected_fault("vkAllocateMemory");
  check(fault ? *fault : vkAllocateMemory(device_.handle(), &info, nullptr, &b->memory),
        "vkAllocateMemory of " + std::to_string(size >> 20) + " MiB");
  device_.count_created();
  b->size = size;
  b->type = type;
  b->dedicated = dedicated;
  b->host_use = host_use;
  b->free[0] = size;
  // Device buffers stay unmapped on a discrete GPU even where their type is host-visible
  // (resizable BAR), so that the staging path is the one taken, and tested, there.
  const bool mappable = (mem.memoryTypes[type].propertyFlags & kMappable) == kMappable;
  if (mappable && (host_use || unified_)) {
    const VkResult r = vkMapMemory(device_.handle(), b->memory, 0, VK_WHOLE_SIZE, 0, &b->mapped);
    if (r != VK_SUCCESS) {
      device_.count_destroyed(b->memory);
      vkFreeMemory(device_.handle(), b->memory, nullptr);
    }
    check(r, "vkMapMemory");
  }
  for (uint32_t i = 0; i < blocks_.size(); ++i)
    if (!blocks_[i]) {
      blocks_[i] = std::move(b);
      return i;
    }
  blocks_.push_back(std::move(b));
  return static_cast<uint32_t>(blocks_.size() - 1);
}

bool MemoryAllocator::carve(Block& b, VkDeviceSize size, VkDeviceSize alignment, VkDeviceSize& offset) {
  for (auto it = b.free.begin(); it != b.free.end(); ++it) {
    const VkDeviceSize start = align_up(it->first, alignment);
    const VkDeviceSize end = it->first + it->second;
    if (start + size > end) continue;
    const VkDeviceSize head = start - it->first;
    const VkDeviceSize tail_start = start + size;
    b.free.erase(it);
    if (head > 0) b.free[start - head] = head;
    if (tail_start < end) b.free[tail_start] = end - tail_start;
    offset = start;
    return true;
  }
  return false;
}

Allocation MemoryAllocator::allocate(const VkMemoryRequirements& req, MemoryUse use) {
  const uint32_t type = choose_type(req.memoryTypeBits, use);
  // Host-visible ranges are flushed/invalidated by atom: keep allocations atom-aligned.
  const VkDeviceSize alignment = std::max(req.alignment, device_.limits().nonCoherentAtomSize);
  const VkDeviceSize size = align_up(std::max<VkDeviceSize>(req.size, 1), alignment);
  Allocation a;
  a.size = size;
  auto finish = [&](uint32_t index) {
    Block& b = *blocks_[index];
    a.memory = b.memory;
    a.block = index;
    a.mapped = b.mapped ? static_cast<std::byte*>(b.mapped) + a.offset : nullptr;
    in_use_ += size;
    return a;
  };
  const bool host_use = use == MemoryUse::Host;
  if (size > kBlockSize / 4) {
    const uint32_t index = new_block(type, size, true, host_use);
    blocks_[index]->free.clear();
    return finish(index);
  }
  for (uint32_t i = 0; i < blocks_.size(); ++i)
    if (blocks_[i] && !blocks_[i]->dedicated && blocks_[i]->type == type && blocks_[i]->host_use == host_use &&
        carve(*blocks_[i], size, alignment, a.offset))
      return finish(i);
  const uint32_t index = new_block(type, kBlockSize, false, host_use);
  carve(*blocks_[index], size, alignment, a.offset);
  return finish(index);
}

void MemoryAllocator::release(const Allocation& a) {
  if (a.memory == VK_NULL_HANDLE) return;
  in_use_ -= a.size;
  auto& b = blocks_.at(a.block);
  if (b->dedicated) {
    if (b->mapped) vkUnmapMemory(device_.handle(), b->memory);
    device_.count_destroyed(b->memory);
    vkFreeMemory(device_.handle(), b->memory, nullptr);
    b.reset();
    return;
  }
  // Insert and merge with the neighbours on either side.
  auto [it, _] = b->free.emplace(a.offset, a.size);
  auto next = std::next(it);
  if (next != b->free.end() && it->first + it->second == next->first) {
    it->second += next->second;
    b->free.erase(next);
  }
  if (it != b->free.begin()) {
    auto prev = std::prev(it);
    if (prev->first + prev->second == it->first) {
      prev->second += it->second;
      b->free.erase(it);
    }
  }
}

VkDeviceSize MemoryAllocator::bytes_reserved() const {
  VkDeviceSize total = 0;
  for (const auto& b : blocks_)
    if (b) total += b->size;
  return total;
}

}  // namespace vkp::vk
