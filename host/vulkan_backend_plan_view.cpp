// VulkanBackend's plan-view density kernel (seed 004): shaders/plan_view_density_clear.comp, then
// shaders/plan_view_density.comp.
#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "host/vulkan_backend_support.h"

namespace vkp {

using vk_internal::dev;

namespace {

// The shaders' push-constant blocks, each starting with {base, count}; a pipeline is made only
// when its struct's size is the one the shader's SPIR-V declares (vk::check_pipeline_desc).
struct PlanViewClearPush {
  uint32_t base, count;
};
struct PlanViewDensityPush {
  uint32_t base, count, width, columns, rows;
  float inv_fx, inv_fy, cx, cy, min_height, max_height, max_depth, area_scale, inv_cell, x0, z0;
  float rotation[9];
  float translation[3];
};

}  // namespace

void VulkanBackend::run_plan_view_density(const Buffer& depth, const PlanViewParams& p, Buffer& density) {
  const PlanViewClearPush clear{0, static_cast<uint32_t>(p.grid.cells())};
  const vk::Binding cleared[] = {{&dev(density), vk::Access::Write}};
  dispatch(ShaderId::plan_view_density_clear, cleared, clear);
  PlanViewDensityPush push{0,
                           static_cast<uint32_t>(p.image.pixels()),
                           static_cast<uint32_t>(p.image.width),
                           static_cast<uint32_t>(p.grid.columns),
                           static_cast<uint32_t>(p.grid.rows),
                           p.inv_fx,
                           p.inv_fy,
                           p.cx,
                           p.cy,
                           p.min_height_m,
                           p.max_height_m,
                           p.max_depth_m,
                           p.area_scale,
                           p.grid.inv_cell(),
                           p.grid.x0_m,
                           p.grid.z0_m,
                           {},
                           {}};
  for (int i = 0; i < 9; ++i) push.rotation[i] = p.rotation[static_cast<size_t>(i)];
  for (int i = 0; i < 3; ++i) push.translation[i] = p.translation[static_cast<size_t>(i)];
  // The recorder puts the barrier between the passes: this one adds into what the first cleared.
  const vk::Binding scatter[] = {{&dev(depth), vk::Access::Read}, {&dev(density), vk::Access::ReadWrite}};
  dispatch(ShaderId::plan_view_density, scatter, push);
}

}  // namespace vkp
