// VulkanBackend's depth-slice kernels (seed 003): shaders/depth_slice_codes.comp,
// shaders/slice_histogram_clear.comp + shaders/slice_histogram.comp, shaders/slice_masks.comp.
#include <array>

#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "host/vulkan_backend_support.h"

namespace vkp {

using vk_internal::dev;

namespace {

// The shaders' push-constant blocks, each starting with {base, count}; a pipeline is made only
// when its struct's size is the one the shader's SPIR-V declares (vk::check_pipeline_desc).
struct SliceCodesPush {
  uint32_t base, count, pixels;
  float near_mm, far_mm, codes_per_mm;
};
struct SliceHistogramClearPush {
  uint32_t base, count;
};
struct SliceHistogramPush {
  uint32_t base, count, pixels;
};
struct SliceMasksPush {
  uint32_t base, count;
};

uint32_t words_of(size_t pixels) { return static_cast<uint32_t>(gray_bytes(pixels) / 4); }

}  // namespace

void VulkanBackend::run_depth_slice_codes(const Buffer& depth, Buffer& codes, const DepthSliceParams& p) {
  const SliceCodesPush push{0,
                            words_of(p.image.pixels()),
                            static_cast<uint32_t>(p.image.pixels()),
                            p.near_m * 1000.0f,
                            p.far_m * 1000.0f,
                            p.codes_per_mm()};
  const vk::Binding b[] = {{&dev(depth), vk::Access::Read}, {&dev(codes), vk::Access::Write}};
  dispatch(ShaderId::depth_slice_codes, b, push);
}

void VulkanBackend::run_slice_histogram(const Buffer& codes, const ImageShape& image, Buffer& histogram) {
  const SliceHistogramClearPush clear{0, static_cast<uint32_t>(kSliceBins)};
  const vk::Binding cleared[] = {{&dev(histogram), vk::Access::Write}};
  dispatch(ShaderId::slice_histogram_clear, cleared, clear);
  // The recorder puts the barrier between the passes: this one adds into what the first cleared.
  const SliceHistogramPush push{0, words_of(image.pixels()), static_cast<uint32_t>(image.pixels())};
  const vk::Binding counted[] = {{&dev(codes), vk::Access::Read}, {&dev(histogram), vk::Access::ReadWrite}};
  dispatch(ShaderId::slice_histogram, counted, push);
}

void VulkanBackend::run_slice_masks(const Buffer& codes, const ImageShape& image, std::span<const SliceRange> slices,
                                    Buffer& masks) {
  const std::array<uint32_t, kSliceBins> table = slice_words(slices);
  const vk::DeviceBuffer& words = constants(table.data(), sizeof table);
  const SliceMasksPush push{0, static_cast<uint32_t>(image.pixels())};
  const vk::Binding b[] = {{&dev(codes), vk::Access::Read}, {&words, vk::Access::Read}, {&dev(masks), vk::Access::Write}};
  dispatch(ShaderId::slice_masks, b, push);
}

}  // namespace vkp
