// VulkanBackend's kernels of seed 000: shaders/edge_gradients.comp, shaders/integral_image_rows.comp
// + shaders/integral_image_cols.comp, shaders/template_scores.comp.
#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "host/vulkan_backend_support.h"

namespace vkp {

using vk_internal::dev;

namespace {

// The shaders' push-constant blocks, each starting with {base, count}.
struct EdgeGradientsPush {
  uint32_t base, count, width, height, use_mask;
};
struct IntegralRowsPush {
  uint32_t base, count, width, height, bits;
};
struct IntegralColsPush {
  uint32_t base, count, height;
};
struct TemplateScoresPush {
  uint32_t base, count, width, height, templates;
  float asc_low, asc_high;
  uint32_t asc_upper_percent, asc_step, asc_edge;
};

}  // namespace

void VulkanBackend::run_edge_gradients(const Buffer& image, const Buffer* mask, Buffer& vertical,
                                       Buffer& horizontal, const ImageShape& shape) {
  const EdgeGradientsPush push{0, static_cast<uint32_t>((shape.pixels() + 1) / 2), static_cast<uint32_t>(shape.width),
                               static_cast<uint32_t>(shape.height), mask != nullptr ? 1u : 0u};
  // Without a mask the shader never reads binding 1; the image stands in for it.
  const vk::Binding b[] = {{&dev(image), vk::Access::Read},
                           {&dev(mask != nullptr ? *mask : image), vk::Access::Read},
                           {&dev(vertical), vk::Access::Write},
                           {&dev(horizontal), vk::Access::Write}};
  dispatch(ShaderId::edge_gradients, b, push);
}

void VulkanBackend::run_integral_image(const Buffer& plane, Buffer& integral, const IntegralImageParams& p) {
  const uint32_t width = static_cast<uint32_t>(p.image.width), height = static_cast<uint32_t>(p.image.height);
  const IntegralRowsPush rows{0, height + 1, width, height, static_cast<uint32_t>(p.input)};
  const vk::Binding r[] = {{&dev(plane), vk::Access::Read}, {&dev(integral), vk::Access::Write}};
  dispatch(ShaderId::integral_image_rows, r, rows);
  // The recorder puts the barrier between the passes: this one sums down what the first wrote.
  const IntegralColsPush cols{0, width + 1, height};
  const vk::Binding c[] = {{&dev(integral), vk::Access::ReadWrite}};
  dispatch(ShaderId::integral_image_cols, c, cols);
}

void VulkanBackend::run_template_scores(const Buffer& gradient_integral, const Buffer& mask_integral,
                                        const Buffer& horizontal, const Buffer& windows, const Buffer& templates,
                                        const Buffer& codebook, const TemplateScoreParams& p, Buffer& scores) {
  if (p.windows == 0) return;
  const TemplateScoresPush push{0,
                                static_cast<uint32_t>(p.windows),
                                static_cast<uint32_t>(p.image.width),
                                static_cast<uint32_t>(p.image.height),
                                static_cast<uint32_t>(p.templates),
                                p.asc_low,
                                p.asc_high,
                                static_cast<uint32_t>(p.asc_upper_percent),
                                static_cast<uint32_t>(p.asc_step),
                                static_cast<uint32_t>(p.asc_edge)};
  const vk::Binding b[] = {{&dev(gradient_integral), vk::Access::Read}, {&dev(mask_integral), vk::Access::Read},
                           {&dev(horizontal), vk::Access::Read},        {&dev(windows), vk::Access::Read},
                           {&dev(templates), vk::Access::Read},         {&dev(codebook), vk::Access::Read},
                           {&dev(scores), vk::Access::Write}};
  dispatch(ShaderId::template_scores, b, push);
}

}  // namespace vkp
