// The on-disk pipeline cache: shader compilation by the driver is the slowest part of start-up,
// so compiled pipelines are kept between runs, one file per device (vendor, device, cache UUID).
#pragma once
#include <filesystem>

#include <vulkan/vulkan.h>

#include "host/vulkan/device.h"

namespace vkp::vk {

class PipelineCache {
 public:
  // path empty: an in-memory cache only. A file written by another device or driver is ignored.
  PipelineCache(const Device& device, std::filesystem::path path);
  ~PipelineCache();  // saves, ignoring failures (a cache is an optimisation)
  PipelineCache(const PipelineCache&) = delete;
  PipelineCache& operator=(const PipelineCache&) = delete;

  VkPipelineCache handle() const { return cache_; }
  const std::filesystem::path& path() const { return path_; }
  bool loaded_from_disk() const { return loaded_; }
  void save() const;  // atomically: temp file then rename
  size_t data_bytes() const;  // what save() would write

  // $XDG_CACHE_HOME/vkpeople/, else ~/.cache/vkpeople/, file named after the device; empty when
  // neither variable is set.
  static std::filesystem::path default_path(const PhysicalDeviceInfo& device);

 private:
  const Device& device_;
  std::filesystem::path path_;
  VkPipelineCache cache_ = VK_NULL_HANDLE;
  bool loaded_ = false;
};

}  // namespace vkp::vk
