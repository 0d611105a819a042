// Choosing where the kernels run: the Vulkan device (any vendor's GPU, or Mesa's lavapipe on a
// CPU) or the CPU reference backend, which computes the same results.
//
//   vkp::CreatedBackend b = vkp::create_backend(vkp::BackendKind::Auto);
//   // b.info.kind says what was chosen, b.info.fallback_reason why Auto fell back to the CPU
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace vkp {

class Backend;  // the kernel set; made by create_backend, shared by detectors and matchers

enum class BackendKind {
  Auto,    // the best Vulkan device, else the CPU backend (never an error for want of a device)
  Cpu,     // the CPU reference kernels
  Vulkan,  // a Vulkan device; an Error (ErrorCode::Unsupported) when there is none
};

const char* to_string(BackendKind kind);  // "auto", "cpu", "vulkan"

struct VulkanOptions {
  // Index of the device in the order the Vulkan loader lists them (`vkpeople info`); default:
  // the best one, discrete > integrated > virtual > CPU.
  std::optional<int> device_index;
  // The Khronos validation layer; an Error when it is not installed. Default off.
  bool validation = false;
  // Compiled pipelines are kept in this file between runs; default (empty):
  // $XDG_CACHE_HOME/vkpeople/pipelines-VENDOR-DEVICE.bin, else ~/.cache/vkpeople/...
  std::filesystem::path pipeline_cache_path;
  // Off: compile every pipeline afresh and write no cache file. Default on.
  bool use_pipeline_cache = true;
  // Device-local buffers with staging copies even on unified memory (the discrete-GPU path on
  // lavapipe, for tests). Default off.
  bool force_staging = false;
  // Work-group size of every kernel, invocations; 0 (default) = chosen from the device (64 on a
  // CPU device, 256 on a GPU, within the device's limits).
  uint32_t local_size = 0;
  // rdsf_score keeps a window's corner lattice in shared memory where it fits (faster; both
  // paths give identical scores). Default on.
  bool rdsf_shared_lattice = true;
};

// The options as the environment sets them on top of `base`, for programs that want the
// variables the vkpeople command reads: VKPEOPLE_DEVICE=N, VKPEOPLE_VALIDATION=1,
// VKPEOPLE_PIPELINE_CACHE=PATH|off, VKPEOPLE_FORCE_STAGING=1, VKPEOPLE_LOCAL_SIZE=N.
// Throws Error (InvalidArgument) naming the variable when a value does not parse.
VulkanOptions vulkan_options_from_environment(VulkanOptions base = {});

struct CpuOptions {
  // Threads the CPU backend splits each kernel over, the calling thread included (one pool per
  // backend, made with it); 0 (default) = std::thread::hardware_concurrency(). Results are the
  // same bits for any count.
  unsigned threads = 0;
};

struct BackendInfo {
  BackendKind kind = BackendKind::Cpu;  // what runs the kernels: Cpu or Vulkan, never Auto
  std::string name;                     // "cpu" or the Vulkan device's name
  std::string description;              // "vulkan: NAME (DRIVER VERSION)" or "cpu: ...": outputs' "backend"
  std::string fallback_reason;          // why Auto chose the CPU ("" when it did not fall back)
};

struct CreatedBackend {
  std::shared_ptr<Backend> backend;
  BackendInfo info;
};

// Creates the backend; Auto falls back to the CPU when no Vulkan device works, and says why in
// info.fallback_reason (and once through the log callback, at Warning) instead of failing.
// `cpu` configures the CPU backend (chosen, or fallen back to).
CreatedBackend create_backend(BackendKind kind = BackendKind::Auto, const VulkanOptions& options = {},
                              const CpuOptions& cpu = {});

// What a backend made by create_backend is.
BackendInfo describe(const Backend& backend);

}  // namespace vkp
