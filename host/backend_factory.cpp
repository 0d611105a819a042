#include "host/backend_factory.h"

#include <iostream>

#include "engine/core/error.h"
#include "host/vulkan_backend.h"
#include "kernels_cpu/cpu_backend.h"

namespace vkp {

std::unique_ptr<Backend> make_backend(const BackendChoice& choice) {
  if (choice.name == "cpu") return std::make_unique<CpuBackend>();
  // The command line's choices win over the environment's.
  VulkanOptions options = vulkan_options_from_environment();
  options.validation = options.validation || choice.validation;
  if (choice.device) options.device_index = choice.device;
  if (choice.name == "vulkan") return std::make_unique<VulkanBackend>(options);
  require(choice.name == "auto", "--backend: expected auto, cpu or vulkan, got '" + choice.name + "'");
  try {
    return std::make_unique<VulkanBackend>(options);
  } catch (const Error& e) {
    std::cerr << "vkpeople: no usable Vulkan device (" << e.what() << "); using the CPU backend\n";
    return std::make_unique<CpuBackend>();
  }
}

}  // namespace vkp
