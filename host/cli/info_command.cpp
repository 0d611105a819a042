// vkpeople info: the Vulkan devices found, the one chosen, its limits and subgroup size.
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include <vkpeople/backend.hpp>

#include "host/cli/commands.h"
#include "host/vulkan/device.h"
#include "host/vulkan/instance.h"
#include "host/vulkan/pipeline_cache.h"
#include "host/vulkan_backend.h"

namespace vkp::cli {

namespace {

struct InfoOptions {
  bool json = false;
  std::optional<int> device;
};

nlohmann::json describe(const vk::PhysicalDeviceInfo& d) {
  const auto& l = d.properties.limits;
  nlohmann::json heaps = nlohmann::json::array();
  for (uint32_t i = 0; i < d.memory.memoryHeapCount; ++i)
    heaps.push_back({{"bytes", d.memory.memoryHeaps[i].size},
                     {"device_local", (d.memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) != 0}});
  return {{"index", d.index},
          {"name", d.name()},
          {"type", d.type_name()},
          {"api_version", d.api_version()},
          {"driver", d.driver_name},
          {"driver_info", d.driver_info},
          {"vendor_id", d.properties.vendorID},
          {"device_id", d.properties.deviceID},
          {"subgroup_size", d.subgroup_size},
          {"compute_queue", d.compute_family.has_value()},
          {"timestamp_bits", d.timestamp_valid_bits},
          {"memory_heaps", heaps},
          {"limits",
           {{"max_compute_work_group_count", {l.maxComputeWorkGroupCount[0], l.maxComputeWorkGroupCount[1],
                                              l.maxComputeWorkGroupCount[2]}},
            {"max_compute_work_group_size", {l.maxComputeWorkGroupSize[0], l.maxComputeWorkGroupSize[1],
                                             l.maxComputeWorkGroupSize[2]}},
            {"max_compute_work_group_invocations", l.maxComputeWorkGroupInvocations},
            {"max_compute_shared_memory_bytes", l.maxComputeSharedMemorySize},
            {"max_storage_buffer_range", l.maxStorageBufferRange},
            {"max_push_constants_bytes", l.maxPushConstantsSize},
            {"min_storage_buffer_offset_alignment", l.minStorageBufferOffsetAlignment},
            {"timestamp_period_ns", l.timestampPeriod}}}};
}

void print_text(const nlohmann::json& j) {
  std::cout << "Vulkan devices: " << j["devices"].size() << "\n";
  for (const auto& d : j["devices"]) {
    const bool chosen = !j["chosen"].is_null() && j["chosen"] == d["index"];
    std::cout << (chosen ? " * " : "   ") << "[" << d["index"].get<int>() << "] " << d["name"].get<std::string>()
              << " (" << d["type"].get<std::string>() << ", Vulkan " << d["api_version"].get<std::string>()
              << ", driver " << d["driver"].get<std::string>() << " " << d["driver_info"].get<std::string>() << ")\n"
              << "       subgroup size " << d["subgroup_size"] << ", max work-group size "
              << d["limits"]["max_compute_work_group_size"][0] << ", max groups "
              << d["limits"]["max_compute_work_group_count"][0] << ", shared memory "
              << d["limits"]["max_compute_shared_memory_bytes"] << " B, timestamps "
              << d["timestamp_bits"] << " bits\n";
  }
  if (j.contains("pipeline_cache")) std::cout << "pipeline cache: " << j["pipeline_cache"].get<std::string>() << "\n";
}

int run_info(const InfoOptions& o) {
  vk::Instance instance(vk::InstanceOptions{false, true});
  const auto devices = vk::describe_devices(instance);
  nlohmann::json j;
  j["instance_api_version"] = std::to_string(VK_API_VERSION_MAJOR(instance.api_version())) + "." +
                              std::to_string(VK_API_VERSION_MINOR(instance.api_version()));
  j["devices"] = nlohmann::json::array();
  for (const auto& d : devices) j["devices"].push_back(describe(d));
  j["chosen"] = nullptr;
  std::optional<std::string> error;
  try {
    const VulkanOptions options = vulkan_options_from_environment();
    const auto requested = o.device ? o.device : options.device_index;
    const auto& chosen = devices.at(vk::choose_device(devices, requested));
    j["chosen"] = chosen.index;
    j["chosen_name"] = chosen.name();
    j["pipeline_cache"] = pipeline_cache_file(options, chosen).string();
  } catch (const Error& e) {
    error = e.what();
    j["error"] = e.what();
  }
  if (o.json) std::cout << j.dump(2) << "\n";
  else print_text(j);
  if (error) {
    std::cerr << "vkpeople: " << in_flag_terms(*error) << "\n";
    return 1;
  }
  return 0;
}

CommandRunner add_info_command(CLI::App& app) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Vulkan devices found, the one chosen, its limits and subgroup size");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->add_option("--device", o->device, "index of the Vulkan device to choose (default: best; $VKPEOPLE_DEVICE)")
      ->check(non_negative_number());
  return [o] { return run_info(*o); };
}

const CommandRegistration kRegistration("info", add_info_command);

}  // namespace
}  // namespace vkp::cli
