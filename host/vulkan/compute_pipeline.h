// One compute shader made ready to dispatch: its module, descriptor-set layout (N storage
// buffers at bindings 0..N-1), push-constant range and pipeline, specialised for the device.
// The host's side of the interface (PipelineDesc) is checked against the shader's SPIR-V first.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "host/vulkan/device.h"
#include "host/vulkan/spirv_reflect.h"
#include "shaders/shader_registry.h"

namespace vkp::vk {

struct PipelineDesc {
  ShaderId shader{};
  uint32_t storage_buffers = 0;     // bindings 0 .. storage_buffers-1 of set 0
  uint32_t push_constant_bytes = 0; // starts with the {base, count} header of shaders/common.glsl
  std::vector<uint32_t> specialization;  // constant_id 1, 2, ...; id 0 is the work-group size

  // Pipelines are cached by the whole desc: two descs that differ in anything get two pipelines.
  auto operator<=>(const PipelineDesc&) const = default;
};

// Throws Error naming the shader and both numbers unless `shader` declares exactly the storage
// buffers 0..desc.storage_buffers-1 of set 0, no other descriptor, and a push-constant block of
// desc.push_constant_bytes.
void check_shader_interface(const ShaderInterface& shader, const PipelineDesc& desc);
// desc.shader's interface, reflected from its embedded SPIR-V and checked against desc.
ShaderInterface check_pipeline_desc(const PipelineDesc& desc);

class ComputePipeline {
 public:
  ComputePipeline(const Device& device, VkPipelineCache cache, const PipelineDesc& desc, uint32_t local_size);
  ~ComputePipeline();
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  VkPipeline handle() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }
  VkDescriptorSetLayout set_layout() const { return set_layout_; }
  const PipelineDesc& desc() const { return desc_; }
  const ShaderInterface& shader_interface() const { return interface_; }
  uint32_t local_size() const { return local_size_; }

 private:
  void create(VkPipelineCache cache);
  void destroy();  // safe on a partly created pipeline: vkDestroy* ignore null handles

  const Device& device_;
  PipelineDesc desc_;
  ShaderInterface interface_;
  uint32_t local_size_;
  VkShaderModule module_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace vkp::vk
