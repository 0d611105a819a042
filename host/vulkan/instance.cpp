#include "host/vulkan/instance.h"

#include <algorithm>
#include <cstring>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "host/vulkan/vk_check.h"

namespace vkp::vk {

namespace {

std::atomic<uint64_t> g_process_errors{0};

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool has_layer(const char* name) {
  uint32_t n = 0;
  check(vkEnumerateInstanceLayerProperties(&n, nullptr), "vkEnumerateInstanceLayerProperties");
  std::vector<VkLayerProperties> layers(n);
  check(vkEnumerateInstanceLayerProperties(&n, layers.data()), "vkEnumerateInstanceLayerProperties");
  return std::any_of(layers.begin(), layers.end(), [&](const auto& l) { return std::strcmp(l.layerName, name) == 0; });
}

uint32_t loader_version() {
  uint32_t v = VK_API_VERSION_1_0;
  auto enumerate = reinterpret_cast<PFN_vkEnumerateInstanceVersion>(
      vkGetInstanceProcAddr(VK_NULL_HANDLE, "vkEnumerateInstanceVersion"));
  if (enumerate != nullptr) check(enumerate(&v), "vkEnumerateInstanceVersion");
  return v;
}

}  // namespace

Instance::Instance(const InstanceOptions& options) : print_(options.print_messages) {
  const uint32_t loader = loader_version();
  require(loader >= VK_API_VERSION_1_1, "Vulkan: the loader supports only Vulkan 1.0; vkpeople needs 1.1",
          ErrorCode::Unsupported);
  api_version_ = std::min<uint32_t>(loader, VK_API_VERSION_1_3);

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "vkpeople";
  app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.pEngineName = "vkpeople";
  app.apiVersion = api_version_;

  std::vector<const char*> layers, extensions;
  VkDebugUtilsMessengerCreateInfoEXT dbg{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  dbg.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  dbg.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  dbg.pfnUserCallback = &Instance::on_message;
  dbg.pUserData = this;
  if (options.validation) {
    require(has_layer(kValidationLayer), std::string("Vulkan: validation requested but ") + kValidationLayer +
                                             " is not installed (Debian package vulkan-validationlayers)",
            ErrorCode::Unsupported);
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  if (options.validation) info.pNext = &dbg;  // also catches messages from vkCreateInstance itself
  check(vkCreateInstance(&info, nullptr, &instance_), "vkCreateInstance");

  if (options.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create == nullptr) {
      vkDestroyInstance(instance_, nullptr);
      throw Error("Vulkan: vkCreateDebugUtilsMessengerEXT is not available", ErrorCode::Unsupported);
    }
    const VkResult r = create(instance_, &dbg, nullptr, &messenger_);
    if (r != VK_SUCCESS) vkDestroyInstance(instance_, nullptr);
    check(r, "vkCreateDebugUtilsMessengerEXT");
  }
}

Instance::~Instance() {
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy != nullptr) destroy(instance_, messenger_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

std::vector<VkPhysicalDevice> Instance::physical_devices() const {
  uint32_t n = 0;
  check(vkEnumeratePhysicalDevices(instance_, &n, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(n);
  if (n > 0) check(vkEnumeratePhysicalDevices(instance_, &n, devices.data()), "vkEnumeratePhysicalDevices");
  return devices;
}

uint64_t Instance::process_validation_errors() { return g_process_errors.load(); }

VkBool32 Instance::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* self = static_cast<Instance*>(user);
  const bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
  const std::string text = data && data->pMessage ? data->pMessage : "(no message)";
  if (self->print_)
    log_message(error ? LogLevel::Error : LogLevel::Warning,
                (error ? "vulkan validation error: " : "vulkan validation warning: ") + text);
  if (error) {
    self->errors_.fetch_add(1);
    g_process_errors.fetch_add(1);
  }
  return VK_FALSE;
}

}  // namespace vkp::vk
