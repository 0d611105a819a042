#include "host/vulkan/timestamp_queries.h"

#include "host/vulkan/vk_check.h"

namespace vkp::vk {

TimestampQueries::TimestampQueries(const Device& device, uint32_t max_kernels) : device_(device) {
  const uint32_t bits = device.info().timestamp_valid_bits;
  if (bits == 0 || device.limits().timestampPeriod <= 0) return;  // no timestamps: times reported as 0
  capacity_ = max_kernels + 1;
  ns_per_tick_ = device.limits().timestampPeriod;
  mask_ = bits >= 64 ? ~0ull : ((1ull << bits) - 1);
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = capacity_;
  check(vkCreateQueryPool(device.handle(), &info, nullptr, &pool_), "vkCreateQueryPool");
  device.count_created();
}

TimestampQueries::~TimestampQueries() {
  device_.count_destroyed(pool_);
  if (pool_ != VK_NULL_HANDLE) vkDestroyQueryPool(device_.handle(), pool_, nullptr);
}

void TimestampQueries::begin(VkCommandBuffer cmd) {
  labels_.clear();
  unstamped_.clear();
  if (!supported()) return;
  vkCmdResetQueryPool(cmd, pool_, 0, capacity_);
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, 0);
}

void TimestampQueries::mark(VkCommandBuffer cmd, const std::string& kernel) {
  if (!supported() || labels_.size() + 1 >= capacity_) {
    unstamped_.push_back(kernel);
    return;
  }
  labels_.push_back(kernel);
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, static_cast<uint32_t>(labels_.size()));
}

std::vector<KernelTime> TimestampQueries::collect() {
  std::vector<KernelTime> out;
  if (!labels_.empty()) {
    std::vector<uint64_t> ticks(labels_.size() + 1);
    check(vkGetQueryPoolResults(device_.handle(), pool_, 0, static_cast<uint32_t>(ticks.size()),
                                ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "vkGetQueryPoolResults");
    for (size_t i = 0; i < labels_.size(); ++i) {
      const uint64_t dt = ((ticks[i + 1] & mask_) - (ticks[i] & mask_)) & mask_;
      out.push_back({labels_[i], static_cast<double>(dt) * ns_per_tick_ * 1e-6});
    }
  }
  for (const auto& k : unstamped_) out.push_back({k, 0.0});
  labels_.clear();
  unstamped_.clear();
  return out;
}

}  // namespace vkp::vk
