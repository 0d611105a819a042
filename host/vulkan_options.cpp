// The VKPEOPLE_* variables of the Vulkan backend, read here and nowhere else: VulkanBackend takes
// its options as given, so a program linking the library decides whether the environment counts.
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <vkpeople/backend.hpp>

#include "engine/core/error.h"

namespace vkp {

namespace {

// nullptr when unset or empty: an empty variable means "not set", as in most shells' idioms.
const char* variable(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : nullptr;
}

long long integer(const char* name, const char* text, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text, &end, 10);
  require(end != text && *end == '\0' && errno == 0 && v >= lo && v <= hi,
          std::string(name) + ": expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
              ", got '" + text + "'");
  return v;
}

bool flag(const char* name, const char* text) {
  const std::string_view t = text;
  require(t == "0" || t == "1", std::string(name) + ": expected 1 or 0, got '" + text + "'");
  return t == "1";
}

}  // namespace

VulkanOptions vulkan_options_from_environment(VulkanOptions base) {
  if (const char* v = variable("VKPEOPLE_DEVICE")) base.device_index = static_cast<int>(integer("VKPEOPLE_DEVICE", v, 0, 999));
  if (const char* v = variable("VKPEOPLE_VALIDATION")) base.validation = flag("VKPEOPLE_VALIDATION", v);
  if (const char* v = variable("VKPEOPLE_PIPELINE_CACHE")) {
    base.use_pipeline_cache = std::string_view(v) != "off";
    base.pipeline_cache_path = base.use_pipeline_cache ? std::filesystem::path(v) : std::filesystem::path();
  }
  if (const char* v = variable("VKPEOPLE_FORCE_STAGING")) base.force_staging = flag("VKPEOPLE_FORCE_STAGING", v);
  if (const char* v = variable("VKPEOPLE_LOCAL_SIZE"))
    base.local_size = static_cast<uint32_t>(integer("VKPEOPLE_LOCAL_SIZE", v, 0, UINT32_MAX));
  return base;
}

}  // namespace vkp
