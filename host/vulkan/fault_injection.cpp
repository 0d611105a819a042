#include "host/vulkan/fault_injection.h"

#include <atomic>
#include <map>
#include <mutex>

namespace vkp::vk {

namespace {

struct Armed {
  VkResult result;
  int skip, times;
};

std::mutex& faults_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, Armed>& faults() {
  static std::map<std::string, Armed> f;
  return f;
}
std::atomic<bool> any_armed{false};

}  // namespace

void arm_fault(const Fault& f) {
  std::lock_guard lock(faults_mutex());
  faults()[f.call] = {f.result, f.skip, f.times};
  any_armed = true;
}

void clear_faults() {
  std::lock_guard lock(faults_mutex());
  faults().clear();
  any_armed = false;
}

std::optional<VkResult> injected_fault(const char* call) {
  if (!any_armed.load(std::memory_order_relaxed)) return std::nullopt;
  std::lock_guard lock(faults_mutex());
  const auto it = faults().find(call);
  if (it == faults().end()) return std::nullopt;
  Armed& a = it->second;
  if (a.skip > 0) {
    --a.skip;
    return std::nullopt;
  }
  if (a.times <= 0) return std::nullopt;
  --a.times;
  return a.result;
}

}  // namespace vkp::vk
