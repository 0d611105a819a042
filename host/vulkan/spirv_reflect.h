// What a compute shader's SPIR-V declares for the host to fill: the storage buffers of
// descriptor set 0 and the size of its push-constant block. The C++ side of every kernel (its
// vk::Binding list, its push struct) is checked against this when the pipeline is made, so a
// shader and its host code that drift apart fail there with an Error instead of reading past a
// push range or an unbound descriptor on the device.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vkp::vk {

struct ShaderInterface {
  std::vector<uint32_t> storage_buffers;  // binding numbers of set 0's storage buffers, ascending, unique
  uint32_t push_constant_bytes = 0;       // offset of the block's last member + its size; 0 = no block
  uint32_t other_descriptors = 0;         // descriptors that are not storage buffers of set 0
};

// Reads the interface from a SPIR-V module (SPIR-V specification, "Physical Layout of a SPIR-V
// Module and Instruction"). Throws Error naming `shader` for words that are not SPIR-V, and for a
// push-constant member of a type this reader does not size (booleans, matrices, runtime arrays,
// arrays whose length is not a plain constant).
ShaderInterface reflect_shader_interface(std::span<const uint32_t> spirv, const std::string& shader);

}  // namespace vkp::vk
