// The SPIR-V of every shader in shaders/, compiled at build time and embedded in the binary.
#pragma once
#include <cstdint>
#include <span>
#include <string_view>

namespace vkp {
// Words of the shader compiled from shaders/<name>.comp; throws std::out_of_range if unknown.
std::span<const uint32_t> shader_spirv(std::string_view name);
}  // namespace vkp
