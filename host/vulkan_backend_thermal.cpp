// VulkanBackend's thermal filter bank: shaders/thermal_filter.comp.
#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "host/vulkan_backend_support.h"

namespace vkp {

using vk_internal::dev;

namespace {

struct ThermalFilterPush {
  uint32_t base, count, filters;
};

}  // namespace

void VulkanBackend::run_thermal_filter(const Buffer& image, const Buffer& bank, const ThermalFilterParams& p,
                                       Buffer& response) {
  const ThermalFilterPush push{0, static_cast<uint32_t>(p.image.pixels()), static_cast<uint32_t>(p.filters)};
  const vk::Binding b[] = {
      {&dev(image), vk::Access::Read}, {&dev(bank), vk::Access::Read}, {&dev(response), vk::Access::Write}};
  dispatch(ShaderId::thermal_filter, b, push);
}

}  // namespace vkp
