// Backend creation by name, for the vkpeople command, tests and benchmarks: BackendChoice is
// what --backend and --device say, with the environment's VulkanOptions underneath.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include <vkpeople/backend.hpp>

#include "engine/kernels/backend.h"

namespace vkp {

struct BackendChoice {
  std::string name = "auto";    // auto | cpu | vulkan
  std::optional<int> device;    // a Vulkan device index
  bool validation = false;      // also on when $VKPEOPLE_VALIDATION=1
  unsigned threads = 0;         // CpuOptions::threads (--threads)
};

BackendKind backend_kind_from_string(const std::string& name);  // Error naming BackendChoice::name otherwise
std::unique_ptr<Backend> make_backend(const BackendChoice& choice);

}  // namespace vkp
