// The interface each shader's SPIR-V declares (host/vulkan/spirv_reflect.h) and the refusal of a
// pipeline or a dispatch whose host side disagrees with it.
#include <array>
#include <cstddef>
#include <initializer_list>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "host/vulkan/buffer.h"
#include "host/vulkan/command_recorder.h"
#include "host/vulkan/compute_pipeline.h"
#include "host/vulkan/pipeline_cache.h"
#include "host/vulkan/spirv_reflect.h"
#include "host/vulkan_backend.h"
#include "shaders/shader_registry.h"
#include "test_support.h"

namespace vkp {
namespace {

using vk::ShaderInterface;

// Runs `f` and expects an Error whose message contains each of `parts`.
template <class F>
void expect_error(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no Error thrown";
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << what << "' lacks '" << p << "'";
  }
}

// A SPIR-V module assembled by hand, for what no shader of shaders/ declares.
struct Assembler {
  std::vector<uint32_t> words{0x07230203u, 0x00010300u, 0u, 64u, 0u};  // magic, 1.3, generator, bound, schema
  void op(uint32_t opcode, std::initializer_list<uint32_t> operands) {
    words.push_back(static_cast<uint32_t>(operands.size() + 1) << 16 | opcode);
    words.insert(words.end(), operands);
  }
};

// Opcodes, decorations and storage classes of the SPIR-V specification used below.
enum : uint32_t {
  kTypeInt = 21, kTypeFloat = 22, kTypeVector = 23, kTypeMatrix = 24, kTypeArray = 28, kTypeRuntimeArray = 29,
  kTypeStruct = 30, kTypePointer = 32, kConstant = 43, kVariable = 59, kDecorate = 71, kMemberDecorate = 72,
  kBlock = 2, kArrayStride = 6, kBinding = 33, kDescriptorSet = 34, kOffset = 35,
  kUniform = 2, kPushConstant = 9, kStorageBuffer = 12,
};

// Push block { uint a; vec4 b; vec4 c[3]; } (offsets 0, 16, 32; stride 16), storage buffers at
// set 0 bindings 0 and 2, a uniform buffer at binding 1.
std::vector<uint32_t> assembled_module() {
  Assembler a;
  a.op(kDecorate, {5, kArrayStride, 16});
  a.op(kMemberDecorate, {6, 0, kOffset, 0});
  a.op(kMemberDecorate, {6, 1, kOffset, 16});
  a.op(kMemberDecorate, {6, 2, kOffset, 32});
  a.op(kDecorate, {6, kBlock});
  a.op(kDecorate, {9, kArrayStride, 4});
  a.op(kMemberDecorate, {10, 0, kOffset, 0});
  a.op(kDecorate, {10, kBlock});
  a.op(kDecorate, {12, kDescriptorSet, 0});
  a.op(kDecorate, {12, kBinding, 0});
  a.op(kDecorate, {13, kDescriptorSet, 0});
  a.op(kDecorate, {13, kBinding, 2});
  a.op(kMemberDecorate, {14, 0, kOffset, 0});
  a.op(kDecorate, {14, kBlock});
  a.op(kDecorate, {16, kDescriptorSet, 0});
  a.op(kDecorate, {16, kBinding, 1});
  a.op(kTypeInt, {1, 32, 0});
  a.op(kTypeFloat, {2, 32});
  a.op(kTypeVector, {3, 2, 4});
  a.op(kConstant, {1, 4, 3});
  a.op(kTypeArray, {5, 3, 4});
  a.op(kTypeStruct, {6, 1, 3, 5});
  a.op(kTypePointer, {7, kPushConstant, 6});
  a.op(kVariable, {7, 8, kPushConstant});
  a.op(kTypeRuntimeArray, {9, 1});
  a.op(kTypeStruct, {10, 9});
  a.op(kTypePointer, {11, kStorageBuffer, 10});
  a.op(kVariable, {11, 12, kStorageBuffer});
  a.op(kVariable, {11, 13, kStorageBuffer});
  a.op(kTypeStruct, {14, 1});
  a.op(kTypePointer, {15, kUniform, 14});
  a.op(kVariable, {15, 16, kUniform});
  return a.words;
}

TEST(ShaderInterface, EveryEmbeddedShaderReflectsToASaneInterface) {
  std::set<std::string> names;
  ASSERT_FALSE(all_shaders().empty());
  for (const ShaderId id : all_shaders()) {
    const std::string name(shader_name(id));
    SCOPED_TRACE(name);
    EXPECT_TRUE(names.insert(name).second) << "two shaders named " << name;
    const ShaderInterface s = vk::reflect_shader_interface(shader_spirv(id), name);
    ASSERT_FALSE(s.storage_buffers.empty());
    for (size_t i = 0; i < s.storage_buffers.size(); ++i) EXPECT_EQ(s.storage_buffers[i], i);
    EXPECT_EQ(s.other_descriptors, 0u);
    // Every block starts with the {base, count} header of shaders/common.glsl and fits the 128
    // bytes that every Vulkan device offers.
    EXPECT_GE(s.push_constant_bytes, 8u);
    EXPECT_LE(s.push_constant_bytes, 128u);
    EXPECT_EQ(s.push_constant_bytes % 4, 0u);
    EXPECT_NO_THROW(vk::check_pipeline_desc(
        {id, static_cast<uint32_t>(s.storage_buffers.size()), s.push_constant_bytes, {}}));
  }
}

TEST(ShaderInterface, DepthQuantizeAsItsSourceDeclaresIt) {
  // shaders/depth_quantize.comp: {base, count, pixels, bins, inv_bin_m}; depth, bins, edges.
  const ShaderInterface s = vk::reflect_shader_interface(shader_spirv(ShaderId::depth_quantize), "depth_quantize");
  EXPECT_EQ(s.storage_buffers, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(s.push_constant_bytes, 20u);
  EXPECT_EQ(shader_name(ShaderId::depth_quantize), "depth_quantize");
}

TEST(ShaderInterface, SizesVectorsAndArraysByTheirStride) {
  const ShaderInterface s = vk::reflect_shader_interface(assembled_module(), "assembled");
  EXPECT_EQ(s.push_constant_bytes, 32u + 3u * 16u);
  EXPECT_EQ(s.storage_buffers, (std::vector<uint32_t>{0, 2}));
  EXPECT_EQ(s.other_descriptors, 1u);  // the uniform buffer
}

TEST(ShaderInterface, GapsAndOtherDescriptorsAreRefused) {
  const ShaderInterface s = vk::reflect_shader_interface(assembled_module(), "assembled");
  expect_error([&] { vk::check_shader_interface(s, {ShaderId::copy_buffer, 2, 80, {}}); },
               {"copy_buffer", "0, 2"});
  ShaderInterface only_other = s;
  only_other.storage_buffers = {0, 1};
  expect_error([&] { vk::check_shader_interface(only_other, {ShaderId::copy_buffer, 2, 80, {}}); },
               {"copy_buffer", "1 descriptor"});
}

TEST(ShaderInterface, MalformedSpirvIsAnError) {
  expect_error([] { vk::reflect_shader_interface(std::vector<uint32_t>{1, 2, 3}, "short"); }, {"short"});
  expect_error([] { vk::reflect_shader_interface(std::vector<uint32_t>{0xdeadbeefu, 0, 0, 1, 0}, "magic"); },
               {"magic"});
  std::vector<uint32_t> truncated = assembled_module();
  truncated.resize(truncated.size() - 1);  // the last instruction now claims a word past the end
  expect_error([&] { vk::reflect_shader_interface(truncated, "truncated"); }, {"truncated", "word count"});
  Assembler matrix;
  matrix.op(kMemberDecorate, {4, 0, kOffset, 0});
  matrix.op(kTypeFloat, {1, 32});
  matrix.op(kTypeVector, {2, 1, 4});
  matrix.op(kTypeMatrix, {3, 2, 4});
  matrix.op(kTypeStruct, {4, 3});
  matrix.op(kTypePointer, {5, kPushConstant, 4});
  matrix.op(kVariable, {5, 6, kPushConstant});
  expect_error([&] { vk::reflect_shader_interface(matrix.words, "m"); }, {"matrix type"});
}

TEST(ShaderInterface, DescWithWrongPushSizeIsRefused) {
  expect_error([] { vk::check_pipeline_desc({ShaderId::depth_quantize, 3, 24, {}}); },
               {"depth_quantize", "20 bytes", "24"});
}

TEST(ShaderInterface, DescWithWrongBindingCountIsRefused) {
  expect_error([] { vk::check_pipeline_desc({ShaderId::rdsf_score, 4, 32, {}}); },
               {"rdsf_score", "5 storage buffers", "4"});
}

TEST(ShaderInterface, PipelineCreationRefusesAMismatch) {
  VKP_REQUIRE_VULKAN(backend);
  auto& vkb = dynamic_cast<VulkanBackend&>(*backend);
  const auto make = [&](const vk::PipelineDesc& desc) {
    vk::ComputePipeline p(vkb.vk_device(), vkb.pipeline_cache().handle(), desc, vkb.local_size());
  };
  EXPECT_NO_THROW(make({ShaderId::depth_quantize, 3, 20, {}}));
  expect_error([&] { make({ShaderId::depth_quantize, 3, 16, {}}); }, {"depth_quantize", "20 bytes", "16"});
  expect_error([&] { make({ShaderId::depth_quantize, 2, 20, {}}); }, {"depth_quantize", "3 storage buffers", "2"});
}

TEST(ShaderInterface, DispatchRefusesPushOrBindingsOfAnotherShape) {
  VKP_REQUIRE_VULKAN(backend);
  auto& vkb = dynamic_cast<VulkanBackend&>(*backend);
  const vk::ComputePipeline pipeline(vkb.vk_device(), vkb.pipeline_cache().handle(),
                                     {ShaderId::depth_quantize, 3, 20, {}}, vkb.local_size());
  auto a = vkb.create_buffer(64), b = vkb.create_buffer(64), c = vkb.create_buffer(64);
  const auto& da = dynamic_cast<const vk::DeviceBuffer&>(*a);
  const auto& db = dynamic_cast<const vk::DeviceBuffer&>(*b);
  const auto& dc = dynamic_cast<const vk::DeviceBuffer&>(*c);
  const vk::Binding three[] = {{&da, vk::Access::Read}, {&db, vk::Access::Write}, {&dc, vk::Access::Read}};
  const vk::Binding two[] = {{&da, vk::Access::Read}, {&db, vk::Access::Write}};
  const std::array<uint32_t, 4> short_push{};
  const std::array<uint32_t, 5> push{};
  expect_error([&] { vkb.recorder().dispatch(pipeline, three, std::as_bytes(std::span(short_push)), 1); },
               {"depth_quantize", "20 bytes", "16"});
  expect_error([&] { vkb.recorder().dispatch(pipeline, two, std::as_bytes(std::span(push)), 1); },
               {"depth_quantize", "3 storage buffers", "2"});
  EXPECT_FALSE(vkb.recorder().has_work());
}

}  // namespace
}  // namespace vkp
