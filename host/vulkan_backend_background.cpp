// VulkanBackend's background-model kernels: shaders/background_classify.comp,
// background_update.comp and mask_morphology.comp.
#include <cstdint>

#include "host/vulkan/command_recorder.h"
#include "host/vulkan/compute_pipeline.h"
#include "host/vulkan_backend.h"
#include "host/vulkan_backend_support.h"

namespace vkp {

using vk_internal::dev;

namespace {

// shaders/background_push.glsl's block; its size is checked against the SPIR-V as every push
// struct's is (vk::check_pipeline_desc).
struct BackgroundPush {
  uint32_t base, count, width, height, channels, k2, floor2, shadow_lo, shadow_hi, shadow_spread, shadow_min_mean,
      alpha_bg, alpha_fg, var_min, var_max;
};
struct MorphologyPush {
  uint32_t base, count, width, height, dilate, radius, columns;
};
struct DespecklePush {
  uint32_t base, count, width, height, min_neighbours;
};

BackgroundPush background_push(const BackgroundKernelParams& p, uint32_t count) {
  return {0,
          count,
          static_cast<uint32_t>(p.shape.width),
          static_cast<uint32_t>(p.shape.height),
          static_cast<uint32_t>(p.channels),
          p.k2_q8,
          p.floor2_q8,
          p.shadow_lo_q8,
          p.shadow_hi_q8,
          p.shadow_spread_q8,
          p.shadow_min_mean_q8,
          p.alpha_bg_q12,
          p.alpha_fg_q12,
          p.var_min_q8,
          p.var_max_q8};
}

}  // namespace

void VulkanBackend::run_background_classify(const Buffer& image, const Buffer& state, const BackgroundKernelParams& p,
                                            Buffer& labels) {
  const BackgroundPush push = background_push(p, static_cast<uint32_t>(gray_bytes(p.shape.pixels()) / 4));
  const vk::Binding b[] = {{&dev(image), vk::Access::Read}, {&dev(state), vk::Access::Read},
                           {&dev(labels), vk::Access::Write}};
  dispatch(ShaderId::background_classify, b, push);
}

void VulkanBackend::run_background_update(const Buffer& image, const Buffer& labels, const BackgroundKernelParams& p,
                                          Buffer& state) {
  const BackgroundPush push = background_push(p, static_cast<uint32_t>(p.shape.pixels()));
  const vk::Binding b[] = {{&dev(image), vk::Access::Read}, {&dev(labels), vk::Access::Read},
                           {&dev(state), vk::Access::ReadWrite}};
  dispatch(ShaderId::background_update, b, push);
}

void VulkanBackend::run_mask_morphology(const Buffer& src, const MorphologyParams& p, Buffer& dst) {
  const MorphologyPush push{0,
                            static_cast<uint32_t>(gray_bytes(p.shape.pixels()) / 4),
                            static_cast<uint32_t>(p.shape.width),
                            static_cast<uint32_t>(p.shape.height),
                            p.op == MorphologyOp::kDilate ? 1u : 0u,
                            static_cast<uint32_t>(p.radius),
                            p.axis == MorphologyAxis::kColumns ? 1u : 0u};
  const vk::Binding b[] = {{&dev(src), vk::Access::Read}, {&dev(dst), vk::Access::Write}};
  dispatch(ShaderId::mask_morphology, b, push);
}

void VulkanBackend::run_mask_despeckle(const Buffer& src, const DespeckleParams& p, Buffer& dst) {
  const DespecklePush push{0, static_cast<uint32_t>(gray_bytes(p.shape.pixels()) / 4),
                           static_cast<uint32_t>(p.shape.width), static_cast<uint32_t>(p.shape.height),
                           static_cast<uint32_t>(p.min_neighbours)};
  const vk::Binding b[] = {{&dev(src), vk::Access::Read}, {&dev(dst), vk::Access::Write}};
  dispatch(ShaderId::mask_despeckle, b, push);
}

}  // namespace vkp
