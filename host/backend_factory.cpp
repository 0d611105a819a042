#include "host/backend_factory.h"

#include <utility>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "host/vulkan_backend.h"
#include "kernels_cpu/cpu_backend.h"

namespace vkp {

namespace {

std::unique_ptr<Backend> make(BackendKind kind, const VulkanOptions& options, const CpuOptions& cpu,
                              std::string& fallback_reason) {
  if (kind == BackendKind::Cpu) return std::make_unique<CpuBackend>(cpu.threads);
  if (kind == BackendKind::Vulkan) return std::make_unique<VulkanBackend>(options);
  try {
    return std::make_unique<VulkanBackend>(options);
  } catch (const Error& e) {
    fallback_reason = e.what();
    log_message(LogLevel::Warning, "no usable Vulkan device (" + fallback_reason + "); using the CPU backend");
    return std::make_unique<CpuBackend>(cpu.threads);
  }
}

}  // namespace

const char* to_string(BackendKind kind) {
  switch (kind) {
    case BackendKind::Auto: return "auto";
    case BackendKind::Cpu: return "cpu";
    case BackendKind::Vulkan: return "vulkan";
  }
  return "?";
}

BackendInfo describe(const Backend& backend) {
  const DeviceInfo d = backend.device();
  BackendInfo info;
  info.kind = dynamic_cast<const CpuBackend*>(&backend) ? BackendKind::Cpu : BackendKind::Vulkan;
  info.name = d.name;
  info.description = d.description;
  return info;
}

CreatedBackend create_backend(BackendKind kind, const VulkanOptions& options, const CpuOptions& cpu) {
  std::string fallback;
  std::shared_ptr<Backend> backend = make(kind, options, cpu, fallback);
  BackendInfo info = describe(*backend);
  info.fallback_reason = std::move(fallback);
  return {std::move(backend), std::move(info)};
}

BackendKind backend_kind_from_string(const std::string& name) {
  if (name == "auto") return BackendKind::Auto;
  if (name == "cpu") return BackendKind::Cpu;
  if (name == "vulkan") return BackendKind::Vulkan;
  throw Error("BackendChoice::name: expected auto, cpu or vulkan, got '" + name + "'");
}

std::unique_ptr<Backend> make_backend(const BackendChoice& choice) {
  const BackendKind kind = backend_kind_from_string(choice.name);
  VulkanOptions options = vulkan_options_from_environment();
  options.validation = options.validation || choice.validation;
  if (choice.device) options.device_index = choice.device;
  std::string fallback;
  return make(kind, options, CpuOptions{choice.threads}, fallback);
}

}  // namespace vkp
