#include "host/vulkan/pipeline_cache.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "host/vulkan/vk_check.h"

namespace vkp::vk {

namespace {

std::vector<char> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The header every implementation writes first (Vulkan spec, vkGetPipelineCacheData).
bool matches_device(const std::vector<char>& data, const VkPhysicalDeviceProperties& p) {
  if (data.size() < sizeof(VkPipelineCacheHeaderVersionOne)) return false;
  VkPipelineCacheHeaderVersionOne h;
  std::memcpy(&h, data.data(), sizeof h);
  return h.headerSize == sizeof(VkPipelineCacheHeaderVersionOne) &&
         h.headerVersion == VK_PIPELINE_CACHE_HEADER_VERSION_ONE && h.vendorID == p.vendorID &&
         h.deviceID == p.deviceID && std::memcmp(h.pipelineCacheUUID, p.pipelineCacheUUID, VK_UUID_SIZE) == 0;
}

}  // namespace

PipelineCache::PipelineCache(const Device& device, std::filesystem::path path) : device_(device), path_(std::move(path)) {
  std::vector<char> data;
  if (!path_.empty()) data = read_file(path_);
  loaded_ = matches_device(data, device.info().properties);
  if (!loaded_) data.clear();
  VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  info.initialDataSize = data.size();
  info.pInitialData = data.empty() ? nullptr : data.data();
  check(vkCreatePipelineCache(device.handle(), &info, nullptr, &cache_), "vkCreatePipelineCache");
  device.count_created();
}

PipelineCache::~PipelineCache() {
  try {
    save();
  } catch (...) {
  }
  device_.count_destroyed(cache_);
  vkDestroyPipelineCache(device_.handle(), cache_, nullptr);
}

size_t PipelineCache::data_bytes() const {
  size_t size = 0;
  check(vkGetPipelineCacheData(device_.handle(), cache_, &size, nullptr), "vkGetPipelineCacheData");
  return size;
}

void PipelineCache::save() const {
  if (path_.empty()) return;
  size_t size = 0;
  check(vkGetPipelineCacheData(device_.handle(), cache_, &size, nullptr), "vkGetPipelineCacheData");
  std::vector<char> data(size);
  check(vkGetPipelineCacheData(device_.handle(), cache_, &size, data.data()), "vkGetPipelineCacheData");
  std::error_code ec;
  std::filesystem::create_directories(path_.parent_path(), ec);
  const auto tmp = std::filesystem::path(path_.string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return;
    out.write(data.data(), static_cast<std::streamsize>(size));
    out.close();  // a failed final flush must not rename a truncated cache into place
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return;
    }
  }
  std::filesystem::rename(tmp, path_, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}

std::filesystem::path PipelineCache::default_path(const PhysicalDeviceInfo& d) {
  std::filesystem::path dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) dir = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home) dir = std::filesystem::path(home) / ".cache";
  else return {};
  char name[64];
  std::snprintf(name, sizeof name, "pipelines-%04x-%04x.bin", d.properties.vendorID, d.properties.deviceID);
  return dir / "vkpeople" / name;
}

}  // namespace vkp::vk
