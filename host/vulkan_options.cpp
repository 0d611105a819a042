#include <cstdlib>
#include <cstring>
#include <string>

#include <vkpeople/backend.hpp>

#include "engine/core/error.h"

namespace vkp {

namespace {

const char* variable(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : nullptr;
}

long integer(const char* name, const char* text, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  require(*end == '\0' && v >= lo && v <= hi, std::string(name) + ": expected an integer in " + std::to_string(lo) +
                                                  ".." + std::to_string(hi) + ", got '" + text + "'");
  return v;
}

}  // namespace

VulkanOptions vulkan_options_from_environment(VulkanOptions o) {
  if (const char* v = variable("VKPEOPLE_DEVICE")) o.device_index = static_cast<int>(integer("VKPEOPLE_DEVICE", v, 0, 999));
  if (const char* v = variable("VKPEOPLE_VALIDATION")) o.validation = o.validation || std::strcmp(v, "1") == 0;
  if (const char* v = variable("VKPEOPLE_FORCE_STAGING")) o.force_staging = o.force_staging || std::strcmp(v, "1") == 0;
  if (const char* v = variable("VKPEOPLE_LOCAL_SIZE"))
    o.local_size = static_cast<uint32_t>(integer("VKPEOPLE_LOCAL_SIZE", v, 1, 1 << 20));
  if (const char* v = variable("VKPEOPLE_PIPELINE_CACHE")) {
    if (std::strcmp(v, "off") == 0)
      o.use_pipeline_cache = false;
    else
      o.pipeline_cache_path = v;
  }
  return o;
}

}  // namespace vkp
