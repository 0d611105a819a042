// --backend auto|cpu|vulkan, as DESIGN.md says: auto takes the first Vulkan device and falls
// back to the CPU with one line on stderr; vulkan without a device is an error.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "engine/kernels/backend.h"

namespace vkp {

struct BackendChoice {
  std::string name = "auto";    // auto | cpu | vulkan
  std::optional<int> device;    // --device N
  bool validation = false;      // or $VKPEOPLE_VALIDATION=1 (vulkan_options_from_environment)
};

std::unique_ptr<Backend> make_backend(const BackendChoice& choice);

}  // namespace vkp
