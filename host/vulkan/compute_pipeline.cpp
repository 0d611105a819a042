#include "host/vulkan/compute_pipeline.h"

#include "engine/core/error.h"
#include "host/vulkan/vk_check.h"

namespace vkp::vk {

void check_shader_interface(const ShaderInterface& shader, const PipelineDesc& desc) {
  const std::string name(shader_name(desc.shader));
  const auto& buffers = shader.storage_buffers;
  for (size_t i = 0; i < buffers.size(); ++i) {
    if (buffers[i] == i) continue;
    std::string found;
    for (uint32_t b : buffers) found += (found.empty() ? "" : ", ") + std::to_string(b);
    throw Error("shader " + name + ": storage buffers must sit at bindings 0..N-1 of set 0, found " + found);
  }
  require(shader.other_descriptors == 0, "shader " + name + ": declares " + std::to_string(shader.other_descriptors) +
                                             " descriptor(s) other than storage buffers of set 0, which the host "
                                             "never binds");
  require(buffers.size() == desc.storage_buffers,
          "shader " + name + ": binds " + std::to_string(buffers.size()) + " storage buffers but the host passes " +
              std::to_string(desc.storage_buffers));
  require(shader.push_constant_bytes >= 8, "shader " + name + ": its push-constant block of " +
                                               std::to_string(shader.push_constant_bytes) +
                                               " bytes lacks the {base, count} header of shaders/common.glsl");
  require(shader.push_constant_bytes == desc.push_constant_bytes,
          "shader " + name + ": its push-constant block is " + std::to_string(shader.push_constant_bytes) +
              " bytes but the host's push struct is " + std::to_string(desc.push_constant_bytes));
}

ShaderInterface check_pipeline_desc(const PipelineDesc& desc) {
  ShaderInterface shader = reflect_shader_interface(shader_spirv(desc.shader), std::string(shader_name(desc.shader)));
  check_shader_interface(shader, desc);
  return shader;
}

ComputePipeline::ComputePipeline(const Device& device, VkPipelineCache cache, const PipelineDesc& desc,
                                 uint32_t local_size)
    : device_(device), desc_(desc), local_size_(local_size) {
  try {
    create(cache);
  } catch (...) {
    destroy();
    throw;
  }
}

void ComputePipeline::create(VkPipelineCache cache) {
  const PipelineDesc& desc = desc_;
  const Device& device = device_;
  const VkDevice dev = device.handle();
  const std::string name(shader_name(desc.shader));
  const auto spirv = shader_spirv(desc.shader);
  interface_ = check_pipeline_desc(desc);
  require(desc.push_constant_bytes <= device.limits().maxPushConstantsSize,
          "shader " + name + ": push constants exceed the device's " +
              std::to_string(device.limits().maxPushConstantsSize) + " bytes");

  VkShaderModuleCreateInfo module{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module.codeSize = spirv.size_bytes();
  module.pCode = spirv.data();
  check(vkCreateShaderModule(dev, &module, nullptr, &module_), "vkCreateShaderModule for " + name);
  device_.count_created();

  std::vector<VkDescriptorSetLayoutBinding> bindings(desc.storage_buffers);
  for (uint32_t i = 0; i < desc.storage_buffers; ++i)
    bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo set{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set.bindingCount = desc.storage_buffers;
  set.pBindings = bindings.data();
  check(vkCreateDescriptorSetLayout(dev, &set, nullptr, &set_layout_), "vkCreateDescriptorSetLayout for " + name);
  device_.count_created();

  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, desc.push_constant_bytes};
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = 1;
  layout.pSetLayouts = &set_layout_;
  layout.pushConstantRangeCount = desc.push_constant_bytes ? 1 : 0;
  layout.pPushConstantRanges = &push;
  check(vkCreatePipelineLayout(dev, &layout, nullptr, &layout_), "vkCreatePipelineLayout for " + name);
  device_.count_created();

  std::vector<uint32_t> values{local_size_};
  values.insert(values.end(), desc.specialization.begin(), desc.specialization.end());
  std::vector<VkSpecializationMapEntry> entries(values.size());
  for (uint32_t i = 0; i < values.size(); ++i) entries[i] = {i, i * 4u, 4};
  VkSpecializationInfo spec{static_cast<uint32_t>(entries.size()), entries.data(), values.size() * 4, values.data()};

  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module_;
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = &spec;
  info.layout = layout_;
  check(vkCreateComputePipelines(dev, cache, 1, &info, nullptr, &pipeline_), "vkCreateComputePipelines for " + name);
  device_.count_created();
}

ComputePipeline::~ComputePipeline() { destroy(); }

void ComputePipeline::destroy() {
  const VkDevice dev = device_.handle();
  for (const auto h : {static_cast<void*>(pipeline_), static_cast<void*>(layout_), static_cast<void*>(set_layout_),
                       static_cast<void*>(module_)})
    device_.count_destroyed(h);
  vkDestroyPipeline(dev, pipeline_, nullptr);
  vkDestroyPipelineLayout(dev, layout_, nullptr);
  vkDestroyDescriptorSetLayout(dev, set_layout_, nullptr);
  vkDestroyShaderModule(dev, module_, nullptr);
}

}  // namespace vkp::vk
