// A test seam in the Vulkan runtime: makes chosen calls report a failure, as a driver would, so
// that tests drive out of device memory, a lost device or a missing feature down the very paths
// that real faults take. Unarmed, a guarded call costs one atomic load.
//
// Guarded calls and what an armed fault does there:
//   vkCreateDevice      not called; the fault's result (e.g. VK_ERROR_FEATURE_NOT_PRESENT)
//   vkAllocateMemory    not called; the fault's result (e.g. VK_ERROR_OUT_OF_DEVICE_MEMORY)
//   vkQueueSubmit       not called; the fault's result (e.g. VK_ERROR_DEVICE_LOST)
//   vkWaitForFences     called (the work finishes), then the fault's result replaces VK_SUCCESS
#pragma once
#include <optional>
#include <string>

#include <vulkan/vulkan.h>

namespace vkp::vk {

struct Fault {
  std::string call;  // one of the guarded calls above
  VkResult result = VK_ERROR_UNKNOWN;
  int skip = 0;      // calls that succeed first
  int times = 1;     // calls that then fail
};

void arm_fault(const Fault& fault);  // replaces any fault armed for the same call
void clear_faults();

// The result an armed fault gives this call of `call`, counting it; nullopt: no fault.
std::optional<VkResult> injected_fault(const char* call);

// Arms a fault for its scope (tests).
class ScopedFault {
 public:
  explicit ScopedFault(const Fault& f) { arm_fault(f); }
  ~ScopedFault() { clear_faults(); }
  ScopedFault(const ScopedFault&) = delete;
  ScopedFault& operator=(const ScopedFault&) = delete;
};

}  // namespace vkp::vk
