// One harness for every kernel's CPU-vs-Vulkan suite, as ncnn's tests/testutil.h runs each layer
// on the reference and on the GPU: a KernelCase says what a kernel reads (host data, uploaded to
// plain buffers), what it writes (each output in a GuardedBuffer, with the tolerance it is held
// to) and how to record it; run_case() runs it on one backend and expect_equivalent() on the CPU
// backend and the shared validation-on Vulkan backend, and compares every output.
//
// Each backend starts its outputs from a different fill pattern, so payload that either backend
// leaves unwritten differs between the two runs and fails the comparison, and every output has a
// guard after it, so a write past its end fails too.
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/kernels/backend.h"

namespace vkp::test {

// How closely two floats must agree. They agree when their bits are equal, or when any bound
// that is set holds. Integer elements are always compared bit for bit.
struct Tolerance {
  double abs = 0;   // |got - want| <= abs
  double rel = 0;   // |got - want| <= rel * max(1, |want|)
  int64_t ulps = 0; // |got - want| <= ulps * (the spacing of floats just above |want|); a 0 must be 0
  bool any_nan_matches = false;  // NaN against NaN of other bits (inputs that make NaN on purpose)

  static Tolerance exact() { return {}; }
  static Tolerance absolute(double a) { return {a, 0, 0, false}; }
  static Tolerance relative(double r) { return {0, r, 0, false}; }
  static Tolerance ulp(int64_t n) { return {0, 0, n, false}; }
  bool agree(float want, float got) const;
  std::string describe() const;
};

enum class Element { kU8, kU16, kU32, kI32, kF32 };
size_t element_bytes(Element e);

// One output buffer: `record` repeats to fill its bytes (one element for a plain array, the
// struct's fields for an array of structs).
struct OutputSpec {
  std::string name;
  size_t bytes = 0;
  std::vector<Element> record;
  Tolerance tolerance;
  std::vector<uint8_t> initial;  // contents before the first frame (in-place outputs); else the fill
};

struct InputSpec {
  std::string name;
  std::vector<uint8_t> bytes;
};

class KernelBuffers;
struct KernelCase;
struct KernelRun;
KernelRun run_case(Backend& backend, const KernelCase& c, uint32_t fill);

// The buffers of one run, by the names the case gave them.
class KernelBuffers {
 public:
  const Buffer& in(const std::string& name) const;
  Buffer& out(const std::string& name);

 private:
  friend KernelRun run_case(Backend& backend, const KernelCase& c, uint32_t fill);
  std::vector<std::pair<std::string, std::unique_ptr<Buffer>>> inputs_;
  std::vector<std::pair<std::string, Buffer*>> outputs_;
};

template <class T>
std::vector<uint8_t> as_bytes(const std::vector<T>& v, size_t bytes = 0) {
  std::vector<uint8_t> out(std::max(bytes, v.size() * sizeof(T)), 0);
  if (!v.empty()) std::memcpy(out.data(), v.data(), v.size() * sizeof(T));
  return out;
}

struct KernelCase {
  std::string kernel;  // named in failure messages
  std::vector<InputSpec> inputs;
  std::vector<OutputSpec> outputs;
  int frames = 1;  // record runs once per frame, each frame submitted before the next opens
  std::function<void(Backend&, KernelBuffers&, int frame)> record;

  // `data` uploaded into a buffer of max(bytes, its size) bytes, zero-padded (images padded to words).
  template <class T>
  KernelCase& input(const std::string& name, const std::vector<T>& data, size_t bytes = 0) {
    inputs.push_back({name, as_bytes(data, bytes)});
    return *this;
  }
  KernelCase& output(const std::string& name, size_t bytes, Element e, Tolerance t = {}) {
    return output(name, bytes, std::vector<Element>{e}, t);
  }
  KernelCase& output(const std::string& name, size_t bytes, std::vector<Element> record, Tolerance t = {}) {
    outputs.push_back({name, bytes, std::move(record), t, {}});
    return *this;
  }
  // An output the kernel updates in place: it starts from `initial` on every backend.
  template <class T>
  KernelCase& in_place(const std::string& name, const std::vector<T>& initial, Element e, Tolerance t = {}) {
    outputs.push_back({name, initial.size() * sizeof(T), {e}, t, as_bytes(initial)});
    return *this;
  }
  const OutputSpec& spec(const std::string& name) const;
};

// What one backend wrote.
struct KernelRun {
  std::string backend;
  std::vector<std::vector<uint8_t>> outputs;  // in the case's output order
  std::vector<bool> guard_intact;
  std::vector<KernelTime> times;  // of the last frame

  template <class T>
  std::vector<T> get(const KernelCase& c, const std::string& name) const {
    const std::vector<uint8_t>& b = outputs.at(index_of(c, name));
    std::vector<T> v(b.size() / sizeof(T));
    if (!v.empty()) std::memcpy(v.data(), b.data(), v.size() * sizeof(T));
    return v;
  }
  // For reference runs built on the host: sets an output's contents (padded with zeros).
  template <class T>
  void set(const KernelCase& c, const std::string& name, const std::vector<T>& v) {
    const size_t i = index_of(c, name);
    outputs.at(i) = as_bytes(v, c.outputs[i].bytes);
    outputs.at(i).resize(c.outputs[i].bytes);
  }
  static size_t index_of(const KernelCase& c, const std::string& name);
};

// The fill words each backend's outputs start from: they differ in every byte, so no element
// type reads them alike, and both are NaN as floats, so no tolerance lets a cell left unwritten pass.
constexpr uint32_t kCpuFill = 0xFFDA5A5Au;
constexpr uint32_t kVulkanFill = 0x7FA5A5A5u;

// Uploads the inputs, runs the frames on `backend` and downloads every output.
KernelRun run_case(Backend& backend, const KernelCase& c, uint32_t fill);

// A run with every output zero and every guard intact, for a host reference to set().
KernelRun reference_run(const KernelCase& c, const std::string& label = "reference");

// got against want, output by output: guards intact (got's), integers equal, floats within the
// output's tolerance. A failure names the output, the first differing element (index, field),
// both values, how many differ and the largest difference.
testing::AssertionResult outputs_match(const KernelCase& c, const KernelRun& want, const KernelRun& got);

struct Equivalence {
  KernelRun cpu, vulkan;
};

// The pool sizes every case runs the CPU backend with: one thread, two, and five (more
// threads than this machine has cores, and chunks of uneven length). Their outputs must be the
// same bits, floats included: a kernel's split over its pool never changes what it computes.
inline constexpr unsigned kCpuThreadCounts[] = {1, 2, 5};

// got against want, every output byte for byte (guards intact), whatever the case's tolerances.
testing::AssertionResult outputs_identical(const KernelCase& c, const KernelRun& want, const KernelRun& got);

// Runs c on the CPU backend with each of kCpuThreadCounts threads, expects their outputs
// identical, then runs it on `vulkan` (test::vulkan_backend(), after VKP_REQUIRE_VULKAN) and
// expects every output to match the one-thread run within the case's tolerances; returns the
// one-thread and the Vulkan runs for the case's own checks (a plain reference, an invariant of
// the result).
Equivalence expect_equivalent(Backend& vulkan, const KernelCase& c);

}  // namespace vkp::test
