// What every host/vulkan_backend*.cpp shares: a push-constant block as bytes, the Vulkan buffer
// behind a Buffer, and VulkanBackend::dispatch. Internal to host/ (the kernel families each define their
// VulkanBackend::run_* overrides in their own vulkan_backend_<family>.cpp).
#pragma once
#include <cstddef>
#include <span>

#include "engine/kernels/backend.h"
#include "engine/core/error.h"
#include "host/vulkan/buffer.h"
#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "shaders/shader_registry.h"

namespace vkp::vk_internal {

template <class T>
std::span<const std::byte> bytes_of(const T& v) {
  return std::as_bytes(std::span<const T, 1>(&v, 1));
}

inline const vk::DeviceBuffer& dev(const Buffer& b) {
  const auto* d = dynamic_cast<const vk::DeviceBuffer*>(&b);
  require(d != nullptr, "Vulkan backend: given a buffer made by another backend");
  return *d;
}

}  // namespace vkp::vk_internal

namespace vkp {

template <class Push>
void VulkanBackend::dispatch(ShaderId shader, std::span<const vk::Binding> bindings, const Push& push,
                             std::vector<uint32_t> specialization) {
  dispatch_bytes(shader, bindings, vk_internal::bytes_of(push), push.count, std::move(specialization));
}

}  // namespace vkp
