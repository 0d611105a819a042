#include "host/vulkan/vk_check.h"

#include "engine/core/error.h"

namespace vkp::vk {

const char* result_name(VkResult r) {
  switch (r) {
#define VKP_CASE(x) \
  case x:           \
    return #x;
    VKP_CASE(VK_SUCCESS)
    VKP_CASE(VK_NOT_READY)
    VKP_CASE(VK_TIMEOUT)
    VKP_CASE(VK_INCOMPLETE)
    VKP_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    VKP_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    VKP_CASE(VK_ERROR_INITIALIZATION_FAILED)
    VKP_CASE(VK_ERROR_DEVICE_LOST)
    VKP_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    VKP_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    VKP_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    VKP_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    VKP_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    VKP_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    VKP_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    VKP_CASE(VK_ERROR_FRAGMENTED_POOL)
    VKP_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    VKP_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    VKP_CASE(VK_ERROR_FRAGMENTATION)
    VKP_CASE(VK_ERROR_UNKNOWN)
#undef VKP_CASE
    default:
      return "VkResult(unknown)";
  }
}

ErrorCode error_code(VkResult r) {
  switch (r) {
    case VK_ERROR_DEVICE_LOST: return ErrorCode::DeviceLost;
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return ErrorCode::OutOfDeviceMemory;
    case VK_ERROR_INCOMPATIBLE_DRIVER:
    case VK_ERROR_INITIALIZATION_FAILED:
    case VK_ERROR_LAYER_NOT_PRESENT:
    case VK_ERROR_EXTENSION_NOT_PRESENT:
    case VK_ERROR_FEATURE_NOT_PRESENT: return ErrorCode::Unsupported;
    default: return ErrorCode::InvalidArgument;
  }
}

void check(VkResult r, const std::string& what) {
  if (r == VK_SUCCESS) return;
  throw Error("Vulkan: " + what + " failed: " + result_name(r) + " (" + std::to_string(static_cast<int>(r)) + ")",
              error_code(r));
}

}  // namespace vkp::vk
