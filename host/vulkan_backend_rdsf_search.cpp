// VulkanBackend's RDSF training-search kernels: shaders/rdsf_pair_bins.comp and
// shaders/rdsf_bin_weights.comp.
#include "host/vulkan/command_recorder.h"
#include "host/vulkan_backend.h"
#include "host/vulkan_backend_support.h"

namespace vkp {

using vk_internal::dev;

namespace {

// The shaders' push-constant blocks, each starting with {base, count}.
struct PairBinsPush {
  uint32_t base, count, quads, samples, rectangles, bins, block_samples, row_words, first_word, lut_bins, divisor;
};
struct BinWeightsPush {
  uint32_t base, count, samples, row_words, slots;
};

}  // namespace

void VulkanBackend::run_rdsf_pair_bins(const Buffer& q, const Buffer& pairs, const Buffer& labels, Buffer& codes,
                                       const rdsf::PairBinsParams& p) {
  const auto quads = static_cast<uint32_t>((p.samples + 3) / 4);
  const PairBinsPush push{0,
                          static_cast<uint32_t>(p.pairs) * quads,
                          quads,
                          static_cast<uint32_t>(p.samples),
                          static_cast<uint32_t>(p.rectangles),
                          static_cast<uint32_t>(p.bins),
                          static_cast<uint32_t>(p.block_samples),
                          static_cast<uint32_t>(p.row_bytes / 4),
                          static_cast<uint32_t>(p.first_sample / 4),
                          static_cast<uint32_t>(p.lut_bins),
                          rdsf::pair_bin_divisor(p.lut_bins)};
  const vk::Binding b[] = {{&dev(q), vk::Access::Read},
                           {&dev(pairs), vk::Access::Read},
                           {&dev(labels), vk::Access::Read},
                           {&dev(codes), vk::Access::Write}};
  dispatch(ShaderId::rdsf_pair_bins, b, push);
}

void VulkanBackend::run_rdsf_bin_weights(const Buffer& codes, const Buffer& weights, Buffer& sums,
                                         const rdsf::BinWeightsParams& p) {
  const BinWeightsPush push{0, static_cast<uint32_t>(p.pairs) * local_size_, static_cast<uint32_t>(p.samples),
                            static_cast<uint32_t>(p.row_bytes / 4), static_cast<uint32_t>(p.slots)};
  const vk::Binding b[] = {{&dev(codes), vk::Access::Read}, {&dev(weights), vk::Access::Read},
                           {&dev(sums), vk::Access::Write}};
  dispatch(ShaderId::rdsf_bin_weights, b, push);
}

}  // namespace vkp
