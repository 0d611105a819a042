#include "host/vulkan/spirv_reflect.h"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include "engine/core/error.h"

namespace vkp::vk {

namespace {

// Numbers of the SPIR-V specification, section 3 ("Binary Form"). Only what sizing a push block
// and finding descriptors needs; every other instruction is skipped by its word count.
constexpr uint32_t kMagic = 0x07230203;
constexpr uint32_t kHeaderWords = 5;

enum Opcode : uint32_t {
  kOpTypeBool = 20,
  kOpTypeInt = 21,
  kOpTypeFloat = 22,
  kOpTypeVector = 23,
  kOpTypeMatrix = 24,
  kOpTypeArray = 28,
  kOpTypeRuntimeArray = 29,
  kOpTypeStruct = 30,
  kOpTypePointer = 32,
  kOpConstant = 43,
  kOpVariable = 59,
  kOpDecorate = 71,
  kOpMemberDecorate = 72,
};

enum Decoration : uint32_t {
  kBufferBlock = 3,
  kArrayStride = 6,
  kBinding = 33,
  kDescriptorSet = 34,
  kOffset = 35,
};

enum StorageClass : uint32_t {
  kUniformConstant = 0,
  kUniform = 2,
  kPushConstant = 9,
  kStorageBuffer = 12,
};

// A type instruction: its opcode and the operands after its result id.
struct Type {
  uint32_t op = 0;
  std::vector<uint32_t> operands;
};

struct Decorations {
  std::optional<uint32_t> binding, set, array_stride;
  bool buffer_block = false;
};

struct Variable {
  uint32_t type, id, storage;
};

class Module {
 public:
  Module(std::span<const uint32_t> words, const std::string& shader);
  ShaderInterface interface() const;

 private:
  [[noreturn]] void fail(const std::string& what) const { throw Error("shader " + shader_ + ": SPIR-V " + what); }
  const Type& type(uint32_t id) const;
  uint32_t operand(const Type& t, size_t k, uint32_t id) const;
  const Decorations* decorations(uint32_t id) const;
  uint64_t size_of(uint32_t id, int depth) const;
  uint64_t struct_size(uint32_t id, int depth) const;

  std::string shader_;
  std::unordered_map<uint32_t, Type> types_;
  std::unordered_map<uint32_t, uint32_t> constants_;  // low word of each OpConstant: array lengths
  std::unordered_map<uint32_t, Decorations> decorations_;
  std::unordered_map<uint32_t, std::map<uint32_t, uint32_t>> member_offsets_;  // struct -> member -> Offset
  std::vector<Variable> variables_;
};

Module::Module(std::span<const uint32_t> words, const std::string& shader) : shader_(shader) {
  if (words.size() < kHeaderWords) fail("module of " + std::to_string(words.size()) + " words is shorter than its header");
  if (words[0] != kMagic) fail("magic number missing (first word " + std::to_string(words[0]) + ")");
  for (size_t i = kHeaderWords; i < words.size();) {
    const uint32_t count = words[i] >> 16, op = words[i] & 0xffffu;
    if (count == 0 || count > words.size() - i)
      fail("instruction at word " + std::to_string(i) + " has a bad word count " + std::to_string(count));
    const std::span<const uint32_t> args = words.subspan(i + 1, count - 1);
    i += count;
    switch (op) {
      case kOpDecorate:
        if (args.size() < 2) fail("OpDecorate without a decoration");
        if (args[1] == kBufferBlock) decorations_[args[0]].buffer_block = true;
        if (args.size() < 3) break;
        if (args[1] == kBinding) decorations_[args[0]].binding = args[2];
        if (args[1] == kDescriptorSet) decorations_[args[0]].set = args[2];
        if (args[1] == kArrayStride) decorations_[args[0]].array_stride = args[2];
        break;
      case kOpMemberDecorate:
        if (args.size() >= 4 && args[2] == kOffset) member_offsets_[args[0]][args[1]] = args[3];
        break;
      case kOpTypeBool:
      case kOpTypeInt:
      case kOpTypeFloat:
      case kOpTypeVector:
      case kOpTypeMatrix:
      case kOpTypeArray:
      case kOpTypeRuntimeArray:
      case kOpTypeStruct:
      case kOpTypePointer:
        if (args.empty()) fail("type instruction without a result id");
        types_[args[0]] = {op, std::vector<uint32_t>(args.begin() + 1, args.end())};
        break;
      case kOpConstant:
        if (args.size() >= 3) constants_[args[1]] = args[2];
        break;
      case kOpVariable:
        if (args.size() < 3) fail("OpVariable without a storage class");
        variables_.push_back({args[0], args[1], args[2]});
        break;
      default:
        break;
    }
  }
}

const Type& Module::type(uint32_t id) const {
  const auto it = types_.find(id);
  if (it == types_.end()) fail("id " + std::to_string(id) + " is used as a type but never declared as one");
  return it->second;
}

uint32_t Module::operand(const Type& t, size_t k, uint32_t id) const {
  if (k >= t.operands.size()) fail("type " + std::to_string(id) + " lacks operand " + std::to_string(k));
  return t.operands[k];
}

const Decorations* Module::decorations(uint32_t id) const {
  const auto it = decorations_.find(id);
  return it == decorations_.end() ? nullptr : &it->second;
}

// Bytes a push-constant member occupies: scalars by their width, vectors by their components,
// arrays by length x ArrayStride (the layout's own stride, padding included), structs as blocks.
uint64_t Module::size_of(uint32_t id, int depth) const {
  if (depth > 16) fail("types nested deeper than 16 levels");
  const Type& t = type(id);
  switch (t.op) {
    case kOpTypeInt:
    case kOpTypeFloat: {
      const uint32_t width = operand(t, 0, id);
      if (width == 0 || width % 8 != 0) fail("scalar of " + std::to_string(width) + " bits");
      return width / 8;
    }
    case kOpTypeVector:
      return static_cast<uint64_t>(operand(t, 1, id)) * size_of(operand(t, 0, id), depth + 1);
    case kOpTypeArray: {
      const Decorations* d = decorations(id);
      if (d == nullptr || !d->array_stride) fail("array type " + std::to_string(id) + " has no ArrayStride");
      const auto length = constants_.find(operand(t, 1, id));
      if (length == constants_.end())
        fail("array type " + std::to_string(id) + " has a length that is not a constant (a specialisation constant?)");
      return static_cast<uint64_t>(length->second) * *d->array_stride;
    }
    case kOpTypeStruct:
      return struct_size(id, depth + 1);
    case kOpTypeBool:
      fail("push-constant member of boolean type (no defined size)");
    case kOpTypeMatrix:
      fail("push-constant member of matrix type (not supported by this reader)");
    case kOpTypeRuntimeArray:
      fail("push-constant member of runtime-array type (no defined size)");
    default:
      fail("push-constant member of unsupported type (opcode " + std::to_string(t.op) + ")");
  }
}

// The block's data ends where its member at the highest Offset ends.
uint64_t Module::struct_size(uint32_t id, int depth) const {
  const Type& t = type(id);
  if (t.op != kOpTypeStruct) fail("type " + std::to_string(id) + " is not a struct");
  if (t.operands.empty()) return 0;
  const auto offsets = member_offsets_.find(id);
  if (offsets == member_offsets_.end() || offsets->second.size() != t.operands.size())
    fail("struct " + std::to_string(id) + " has members without an Offset");
  uint32_t last = 0, last_offset = 0;
  for (const auto& [member, offset] : offsets->second) {
    if (member >= t.operands.size()) fail("struct " + std::to_string(id) + " decorates a member it does not have");
    if (offset >= last_offset) {
      last = member;
      last_offset = offset;
    }
  }
  return last_offset + size_of(t.operands[last], depth);
}

ShaderInterface Module::interface() const {
  ShaderInterface out;
  bool push_seen = false;
  for (const Variable& v : variables_) {
    const bool resource = v.storage == kStorageBuffer || v.storage == kUniform || v.storage == kUniformConstant;
    if (v.storage != kPushConstant && !resource) continue;  // inputs, shared memory, private variables
    const Type& pointer = type(v.type);
    if (pointer.op != kOpTypePointer) fail("variable " + std::to_string(v.id) + " is not of pointer type");
    const uint32_t pointee = operand(pointer, 1, v.type);
    if (v.storage == kPushConstant) {
      if (push_seen) fail("declares more than one push-constant block");
      push_seen = true;
      const uint64_t bytes = struct_size(pointee, 0);
      if (bytes > std::numeric_limits<uint32_t>::max()) fail("push-constant block exceeds 2^32 bytes");
      out.push_constant_bytes = static_cast<uint32_t>(bytes);
      continue;
    }
    // A storage buffer is a StorageBuffer-class block, or (SPIR-V before 1.3) a Uniform-class one
    // decorated BufferBlock. An array of them is several descriptors at one binding, which the
    // host's one-buffer-per-binding Binding list cannot fill, so it counts as "other".
    const Decorations* block = decorations(pointee);
    const bool storage = v.storage == kStorageBuffer || (v.storage == kUniform && block && block->buffer_block);
    const bool single = type(pointee).op == kOpTypeStruct;
    const Decorations* d = decorations(v.id);
    if (d == nullptr || !d->binding || !d->set)
      fail("resource variable " + std::to_string(v.id) + " lacks a DescriptorSet or Binding decoration");
    if (storage && single && *d->set == 0) out.storage_buffers.push_back(*d->binding);
    else ++out.other_descriptors;
  }
  std::sort(out.storage_buffers.begin(), out.storage_buffers.end());
  out.storage_buffers.erase(std::unique(out.storage_buffers.begin(), out.storage_buffers.end()),
                            out.storage_buffers.end());
  return out;
}

}  // namespace

ShaderInterface reflect_shader_interface(std::span<const uint32_t> spirv, const std::string& shader) {
  return Module(spirv, shader).interface();
}

}  // namespace vkp::vk
