#include "host/backend_factory.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

#include "engine/core/error.h"
#include "host/vulkan_backend.h"
#include "kernels_cpu/cpu_backend.h"

namespace vkp {

std::unique_ptr<Backend> make_backend(const BackendChoice& choice) {
  const char* env = std::getenv("VKPEOPLE_VALIDATION");
  VulkanOptions options;
  options.validation = choice.validation || (env && std::strcmp(env, "1") == 0);
  options.device = choice.device;
  if (choice.name == "cpu") return std::make_unique<CpuBackend>();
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
