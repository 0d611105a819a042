// What every host/vulkan_backend*.cpp shares: a push-constant block as bytes and the Vulkan
// buffer behind a Buffer. Internal to host/ (the kernel families each define their
// VulkanBackend::run_* overrides in their own vulkan_backend_<family>.cpp).
#pragma once
#include <cstddef>
#include <span>

#include "engine/kernels/backend.h"
#include "engine/core/error.h"
#include "host/vulkan/buffer.h"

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
