// VulkanBackend's block-matching family: shaders/stereo_prefilter.comp, block_match.comp,
// disparity_lr_check.comp, disparity_to_depth.comp.
#include <algorithm>

#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "host/vulkan_backend_support.h"

namespace vkp {

using vk_internal::dev;

namespace {

// The shaders' push-constant blocks, each starting with {base, count}; a pipeline is made only
// when its struct's size is the one the shader's SPIR-V declares (vk::check_pipeline_desc).
struct PrefilterPush {
  uint32_t base, count, width, height;
  int32_t cap;
};
struct BlockMatchPush {
  uint32_t base, count, width, height, max_disparity, block, uniqueness, texture_threshold, cap, subpixel, use_mask,
      tiles_x;
};
struct LrCheckPush {
  uint32_t base, count, width, height;
  int32_t max_diff16;
};
struct ToDepthPush {
  uint32_t base, count;
  float fx_baseline_16;
};

uint32_t u32(int v) { return static_cast<uint32_t>(v); }

}  // namespace

void VulkanBackend::run_stereo_prefilter(const Buffer& image, Buffer& filtered, const ImageShape& s, int cap) {
  const PrefilterPush push{0, static_cast<uint32_t>(gray_bytes(s.pixels()) / 4), u32(s.width), u32(s.height), cap};
  const vk::Binding b[] = {{&dev(image), vk::Access::Read}, {&dev(filtered), vk::Access::Write}};
  dispatch(ShaderId::stereo_prefilter, b, push);
}

void VulkanBackend::run_block_match(const Buffer& left, const Buffer& right, const Buffer* mask, Buffer& disparity,
                                    const BlockMatchParams& p) {
  // One work group per tile of 8 G columns x min(local_size / G, 64) rows, G = min(4, local_size)
  // (shaders/block_match.comp derives the same geometry from its work-group size).
  const uint32_t runs = std::min(4u, local_size_), tile_w = 8 * runs, tile_h = std::min(local_size_ / runs, 64u);
  const uint32_t tiles_x = (u32(p.shape.width) + tile_w - 1) / tile_w;
  const uint32_t tiles_y = (u32(p.shape.height) + tile_h - 1) / tile_h;
  const BlockMatchPush push{0,
                            tiles_x * tiles_y * local_size_,
                            u32(p.shape.width),
                            u32(p.shape.height),
                            u32(p.max_disparity),
                            u32(p.block),
                            u32(p.uniqueness_percent),
                            u32(p.texture_threshold),
                            u32(p.prefilter_cap),
                            p.subpixel ? 1u : 0u,
                            mask != nullptr ? 1u : 0u,
                            tiles_x};
  // Without a mask the shader never reads binding 2; the left view stands in for it.
  const vk::Binding b[] = {{&dev(left), vk::Access::Read},
                           {&dev(right), vk::Access::Read},
                           {&dev(mask != nullptr ? *mask : left), vk::Access::Read},
                           {&dev(disparity), vk::Access::ReadWrite}};  // atomics on half words
  // The cost and the view select the pipeline (specialisation constants 1 and 2).
  const uint32_t census = p.cost == MatchCost::Census ? 1u : 0u, right_view = p.right_view ? 1u : 0u;
  dispatch(ShaderId::block_match, b, push, {census, right_view});
}

void VulkanBackend::run_disparity_lr_check(const Buffer& left, const Buffer& right, Buffer& out, const ImageShape& s,
                                           int max_diff16) {
  const LrCheckPush push{0, static_cast<uint32_t>(disparity_bytes(s.pixels()) / 4), u32(s.width), u32(s.height),
                         max_diff16};
  const vk::Binding b[] = {{&dev(left), vk::Access::Read}, {&dev(right), vk::Access::Read},
                           {&dev(out), vk::Access::Write}};
  dispatch(ShaderId::disparity_lr_check, b, push);
}

void VulkanBackend::run_disparity_to_depth(const Buffer& disparity, Buffer& depth, const DisparityToDepthParams& p) {
  const ToDepthPush push{0, static_cast<uint32_t>(p.shape.pixels()),
                         static_cast<float>(p.fx_baseline) * static_cast<float>(kDisparityScale)};
  const vk::Binding b[] = {{&dev(disparity), vk::Access::Read}, {&dev(depth), vk::Access::Write}};
  dispatch(ShaderId::disparity_to_depth, b, push);
}

}  // namespace vkp
