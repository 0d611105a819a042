// VulkanBackend's segmentation kernels: shaders/disparity_floor_cut.comp and
// shaders/disparity_segment_cut.comp.
#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "host/vulkan_backend_support.h"

namespace vkp {

using vk_internal::dev;

namespace {

struct FloorCutPush {
  uint32_t base, count, width, height;
  float gx, gy, g0, fx_baseline_16, height_rhs;
};
struct SegmentCutPush {
  uint32_t base, count, width, height, segments;
};

uint32_t u32(int v) { return static_cast<uint32_t>(v); }
uint32_t words(const ImageShape& s) { return static_cast<uint32_t>(disparity_bytes(s.pixels()) / 4); }

}  // namespace

void VulkanBackend::run_disparity_floor_cut(const Buffer& disparity, const DisparityFloorCutParams& p, Buffer& out) {
  const FloorCutPush push{0, words(p.image), u32(p.image.width), u32(p.image.height), p.gx, p.gy, p.g0,
                          p.fx_baseline_16, p.height_rhs};
  const vk::Binding b[] = {{&dev(disparity), vk::Access::Read}, {&dev(out), vk::Access::Write}};
  dispatch(ShaderId::disparity_floor_cut, b, push);
}

void VulkanBackend::run_disparity_segment_cut(const Buffer& disparity, const Buffer& segments,
                                              const DisparitySegmentCutParams& p, Buffer& labels, Buffer& rest) {
  const SegmentCutPush push{0, words(p.image), u32(p.image.width), u32(p.image.height), u32(p.segments)};
  // A frame with no segments still binds a buffer there; the shader reads none of it.
  const vk::Binding b[] = {{&dev(disparity), vk::Access::Read}, {&dev(segments), vk::Access::Read},
                           {&dev(labels), vk::Access::Write}, {&dev(rest), vk::Access::Write}};
  dispatch(ShaderId::disparity_segment_cut, b, push);
}

}  // namespace vkp
