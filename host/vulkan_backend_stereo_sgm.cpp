// VulkanBackend's census and semi-global matching kernels: shaders/census_transform.comp and
// shaders/sgm_*.comp.
#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "host/vulkan_backend_support.h"

namespace vkp {

using vk_internal::dev;

namespace {

// The shaders' push-constant blocks, each starting with {base, count}; a pipeline is made only
// when its struct's size is the one the shader's SPIR-V declares (vk::check_pipeline_desc).
struct CensusPush {
  uint32_t base, count, width, height;
};
struct CostPush {
  uint32_t base, count, width, disparities;
};
struct AggregatePush {
  uint32_t base, count, width, height, p1, p2;
  int32_t dx, dy;
  uint32_t accumulate;
};
struct SelectPush {
  uint32_t base, count, width, height, disparities, uniqueness, words;
};

uint32_t u32(int v) { return static_cast<uint32_t>(v); }

}  // namespace

void VulkanBackend::run_census_transform(const Buffer& image, Buffer& codes, const ImageShape& shape) {
  const CensusPush push{0, static_cast<uint32_t>(shape.pixels()), static_cast<uint32_t>(shape.width),
                        static_cast<uint32_t>(shape.height)};
  const vk::Binding b[] = {{&dev(image), vk::Access::Read}, {&dev(codes), vk::Access::Write}};
  dispatch(ShaderId::census_transform, b, push);
}

void VulkanBackend::run_sgm_cost(const Buffer& census_left, const Buffer& census_right, Buffer& cost,
                                 const SgmCostParams& p) {
  const CostPush push{0, static_cast<uint32_t>(sgm_cost_bytes(p.shape.pixels(), p.disparities) / 4),
                      u32(p.shape.width), u32(p.disparities)};
  const vk::Binding b[] = {{&dev(census_left), vk::Access::Read},
                           {&dev(census_right), vk::Access::Read},
                           {&dev(cost), vk::Access::Write}};
  dispatch(ShaderId::sgm_cost, b, push);
}

// One dispatch per direction; the recorder puts a barrier between them because each reads and
// writes the sum volume.
void VulkanBackend::run_sgm_aggregate(const Buffer& cost, Buffer& sum, const SgmAggregateParams& p) {
  const vk::Binding b[] = {{&dev(cost), vk::Access::Read}, {&dev(sum), vk::Access::ReadWrite}};
  for (int i = 0; i < p.paths; ++i) {
    const SgmDirection r = kSgmDirections[i];
    const AggregatePush push{0,      u32(sgm_line_count(r, p.shape)), u32(p.shape.width), u32(p.shape.height),
                             u32(p.p1), u32(p.p2), r.dx, r.dy, i == 0 ? 0u : 1u};
    dispatch(ShaderId::sgm_aggregate, b, push, {u32(p.disparities)});
  }
}

// Without a right map the dispatch covers the left map's words only, and binding 2 (which the
// shader then never touches) is the left map again.
void VulkanBackend::run_sgm_select(const Buffer& sum, Buffer& left, Buffer* right, const SgmSelectParams& p) {
  const auto words = static_cast<uint32_t>(disparity_bytes(p.shape.pixels()) / 4);
  const SelectPush push{0, right ? 2 * words : words, u32(p.shape.width), u32(p.shape.height), u32(p.disparities),
                        u32(p.uniqueness), words};
  const vk::Binding b[] = {{&dev(sum), vk::Access::Read}, {&dev(left), vk::Access::Write},
                           {&dev(right ? *right : left), vk::Access::Write}};
  dispatch(ShaderId::sgm_select, b, push);
}

}  // namespace vkp
