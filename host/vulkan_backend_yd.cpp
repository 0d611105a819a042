// VulkanBackend's Y-D plane kernels (seed 002): shaders/yd_histogram.comp and
// shaders/scale_adaptive_filter_{depth,columns}.comp.
#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "host/vulkan_backend_support.h"

namespace vkp {

using vk_internal::dev;

namespace {

// The shaders' push-constant blocks, each starting with {base, count}; a pipeline is made only
// when its struct's size is the one the shader's SPIR-V declares (vk::check_pipeline_desc).
struct YdHistogramPush {
  uint32_t base, count, height, bins, shift;
};
struct YdFilterPush {
  uint32_t base, count, columns, bins, tap_words;
};

}  // namespace

void VulkanBackend::run_yd_histogram(const Buffer& disparity, const ImageShape& image, const Buffer& row_limits,
                                     const YdPlaneShape& plane, Buffer& histogram) {
  // One invocation per column: it clears and then fills its own column of the plane.
  const YdHistogramPush push{0, static_cast<uint32_t>(image.width), static_cast<uint32_t>(image.height),
                             static_cast<uint32_t>(plane.bins), static_cast<uint32_t>(plane.shift())};
  const vk::Binding b[] = {{&dev(disparity), vk::Access::Read},
                           {&dev(row_limits), vk::Access::Read},
                           {&dev(histogram), vk::Access::ReadWrite}};
  dispatch(ShaderId::yd_histogram, b, push);
}

void VulkanBackend::run_scale_adaptive_filter(const Buffer& histogram, const Buffer& taps, size_t tap_words,
                                              const YdPlaneShape& plane, Buffer& psi, Buffer& psi_hat) {
  const YdFilterPush push{0, static_cast<uint32_t>(plane.cells()), static_cast<uint32_t>(plane.columns),
                          static_cast<uint32_t>(plane.bins), static_cast<uint32_t>(tap_words)};
  const vk::Binding depth[] = {{&dev(histogram), vk::Access::Read}, {&dev(taps), vk::Access::Read},
                               {&dev(psi), vk::Access::Write}};
  dispatch(ShaderId::scale_adaptive_filter_depth, depth, push);
  // The recorder puts the barrier between the passes: this one reads what the first wrote.
  const vk::Binding columns[] = {{&dev(psi), vk::Access::Read}, {&dev(taps), vk::Access::Read},
                                 {&dev(psi_hat), vk::Access::Write}};
  dispatch(ShaderId::scale_adaptive_filter_columns, columns, push);
}

}  // namespace vkp
