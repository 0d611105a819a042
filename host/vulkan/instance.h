// The Vulkan instance, with the Khronos validation layer and a debug messenger when asked:
// every message the layer reports is counted, so tests can fail on validation errors.
#pragma once
#include <atomic>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace vkp::vk {

struct InstanceOptions {
  bool validation = false;  // VK_LAYER_KHRONOS_validation + debug messenger; an error if absent
  bool print_messages = true;  // pass validation warnings and errors to the log callback
};

class Instance {
 public:
  explicit Instance(const InstanceOptions& options);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance handle() const { return instance_; }
  uint32_t api_version() const { return api_version_; }
  bool validation() const { return messenger_ != VK_NULL_HANDLE; }
  std::vector<VkPhysicalDevice> physical_devices() const;

  // Validation messages of severity error seen so far.
  uint64_t validation_errors() const { return errors_.load(); }
  // Across every instance of the process, including messages sent while one is destroyed.
  static uint64_t process_validation_errors();

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  uint32_t api_version_ = VK_API_VERSION_1_1;
  bool print_ = true;
  std::atomic<uint64_t> errors_{0};
};

}  // namespace vkp::vk
