// Every VkResult is checked: a failure becomes an Error that says which call failed and why.
#pragma once
#include <string>

#include <vulkan/vulkan.h>

#include <vkpeople/error.hpp>

namespace vkp::vk {

const char* result_name(VkResult r);

// Throws Error("Vulkan: <what> failed: VK_ERROR_...") unless r is VK_SUCCESS.
void check(VkResult r, const std::string& what);
// The ErrorCode a failed call reports: device lost, out of device memory, unsupported, ...
ErrorCode error_code(VkResult r);

}  // namespace vkp::vk
