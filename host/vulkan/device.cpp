#include "host/vulkan/device.h"

#include <algorithm>

#include "engine/core/error.h"
#include "host/vulkan/fault_injection.h"
#include "host/vulkan/vk_check.h"

namespace vkp::vk {

namespace {

int type_rank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

void read_subgroup_and_driver(PhysicalDeviceInfo& d) {
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  const bool has_driver_props = d.properties.apiVersion >= VK_API_VERSION_1_2;
  if (has_driver_props) subgroup.pNext = &driver;
  VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  p2.pNext = &subgroup;
  vkGetPhysicalDeviceProperties2(d.handle, &p2);
  d.subgroup_size = subgroup.subgroupSize;
  if (has_driver_props) {
    d.driver_name = driver.driverName;
    d.driver_info = driver.driverInfo;
  }
}

void read_queue_families(PhysicalDeviceInfo& d) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(d.handle, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(d.handle, &n, families.data());
  // Prefer a compute family without graphics (an async compute queue) when there is one.
  for (int pass = 0; pass < 2 && !d.compute_family; ++pass) {
    for (uint32_t i = 0; i < n; ++i) {
      const auto flags = families[i].queueFlags;
      const bool graphics = (flags & VK_QUEUE_GRAPHICS_BIT) != 0;
      if ((flags & VK_QUEUE_COMPUTE_BIT) && (pass == 1 || !graphics)) {
        d.compute_family = i;
        d.timestamp_valid_bits = families[i].timestampValidBits;
        break;
      }
    }
  }
}

}  // namespace

const char* PhysicalDeviceInfo::type_name() const {
  switch (properties.deviceType) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

std::string PhysicalDeviceInfo::api_version() const {
  const uint32_t v = properties.apiVersion;
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

std::vector<PhysicalDeviceInfo> describe_devices(const Instance& instance) {
  std::vector<PhysicalDeviceInfo> out;
  int index = 0;
  for (VkPhysicalDevice handle : instance.physical_devices()) {
    PhysicalDeviceInfo d;
    d.handle = handle;
    d.index = index++;
    vkGetPhysicalDeviceProperties(handle, &d.properties);
    vkGetPhysicalDeviceMemoryProperties(handle, &d.memory);
    if (d.properties.apiVersion < VK_API_VERSION_1_1) continue;  // shaders target Vulkan 1.1
    read_subgroup_and_driver(d);
    read_queue_families(d);
    out.push_back(std::move(d));
  }
  return out;
}

size_t choose_device(const std::vector<PhysicalDeviceInfo>& devices, std::optional<int> requested) {
  require(!devices.empty(), "Vulkan: no Vulkan 1.1 device found (is mesa-vulkan-drivers installed?)",
          ErrorCode::Unsupported);
  if (requested) {
    for (size_t i = 0; i < devices.size(); ++i) {
      if (devices[i].index != *requested) continue;
      require(devices[i].compute_family.has_value(),
              "VulkanOptions::device_index " + std::to_string(*requested) + ": " + devices[i].name() + " has no compute queue");
      return i;
    }
    throw Error("VulkanOptions::device_index " + std::to_string(*requested) + ": no such Vulkan device (found " +
                std::to_string(devices.size()) + "; see vkpeople info)");
  }
  std::optional<size_t> best;
  for (size_t i = 0; i < devices.size(); ++i) {
    if (!devices[i].compute_family) continue;
    if (!best || type_rank(devices[i].properties.deviceType) > type_rank(devices[*best].properties.deviceType))
      best = i;
  }
  require(best.has_value(), "Vulkan: no device with a compute queue", ErrorCode::Unsupported);
  return *best;
}

Device::Device(const Instance&, PhysicalDeviceInfo info) : info_(std::move(info)) {
  require(info_.compute_family.has_value(), "Vulkan: " + info_.name() + " has no compute queue");
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = *info_.compute_family;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkDeviceCreateInfo create{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  create.queueCreateInfoCount = 1;
  create.pQueueCreateInfos = &queue;
  const std::optional<VkResult> fault = injected_fault("vkCreateDevice");
  check(fault ? *fault : vkCreateDevice(info_.handle, &create, nullptr, &device_), "vkCreateDevice for " + info_.name());
  vkGetDeviceQueue(device_, *info_.compute_family, 0, &queue_);
}

Device::~Device() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    vkDestroyDevice(device_, nullptr);
  }
}

bool Device::unified_memory() const {
  const auto t = info_.properties.deviceType;
  return t == VK_PHYSICAL_DEVICE_TYPE_CPU || t == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU;
}

}  // namespace vkp::vk
