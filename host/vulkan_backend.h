// The Vulkan backend: the kernels of engine/kernels/backend.h as the compute shaders of shaders/.
#pragma once
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <vkpeople/backend.hpp>

#include "engine/kernels/backend.h"

namespace vkp::vk {
class Instance;
class Device;
class MemoryAllocator;
class PipelineCache;
class ComputePipeline;
class CommandRecorder;
class DeviceBuffer;
struct PipelineDesc;
struct PhysicalDeviceInfo;
}  // namespace vkp::vk

namespace vkp {


class VulkanBackend final : public Backend {
 public:
  explicit VulkanBackend(const VulkanOptions& options = {});
  ~VulkanBackend() override;

  DeviceInfo device() const override;
  std::unique_ptr<Buffer> create_buffer(size_t bytes) override;

  // The runtime underneath, for `vkpeople info`, benchmarks and tests.
  vk::Instance& instance() { return *instance_; }
  vk::Device& vk_device() { return *device_; }
  vk::CommandRecorder& recorder() { return *recorder_; }
  vk::PipelineCache& pipeline_cache() { return *cache_; }
  bool staging() const { return staging_; }
  uint32_t local_size() const { return local_size_; }

 protected:
  void run_upload(Buffer& dst, const void* src, size_t bytes, size_t offset) override;
  void run_download(const Buffer& src, void* dst, size_t bytes, size_t offset) override;
  void run_begin_frame() override;
  void run_submit() override;
  std::vector<KernelTime> run_wait() override;
  void run_abort_frame() noexcept override;
  void run_depth_quantize(const Buffer& depth, Buffer& bins, const DepthQuantizeParams& params) override;
  void run_integral_histogram(const Buffer& bins, Buffer& integral, const IntegralHistogramShape& shape) override;
  void run_rect_histogram(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& rects, int count,
                          Buffer& counts) override;
  void run_rdsf_score(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& windows,
                      const Buffer& weak, const rdsf::ScoreParams& params, Buffer& scores) override;
  void run_copy_buffer(const Buffer& src, Buffer& dst, size_t bytes) override;

  // --- stereo: census transform and semi-global matching ---
  void run_census_transform(const Buffer& image, Buffer& codes, const ImageShape& shape) override;
  void run_sgm_cost(const Buffer& census_left, const Buffer& census_right, Buffer& cost,
                    const SgmCostParams& params) override;
  void run_sgm_aggregate(const Buffer& cost, Buffer& sum, const SgmAggregateParams& params) override;
  void run_sgm_select(const Buffer& sum, Buffer& left, Buffer* right, const SgmSelectParams& params) override;

  // --- stereo: block matching, left-right check, disparity to depth ---
  void run_stereo_prefilter(const Buffer& image, Buffer& filtered, const ImageShape& shape, int cap) override;
  void run_block_match(const Buffer& left, const Buffer& right, const Buffer* mask, Buffer& disparity,
                       const BlockMatchParams& params) override;
  void run_disparity_lr_check(const Buffer& left, const Buffer& right, Buffer& out, const ImageShape& shape,
                              int max_diff16) override;
  void run_disparity_to_depth(const Buffer& disparity, Buffer& depth, const DisparityToDepthParams& params) override;

  // --- background model and foreground masks ---
  void run_background_classify(const Buffer& image, const Buffer& state, const BackgroundKernelParams& p,
                               Buffer& labels) override;
  void run_background_update(const Buffer& image, const Buffer& labels, const BackgroundKernelParams& p,
                             Buffer& state) override;
  void run_mask_morphology(const Buffer& src, const MorphologyParams& p, Buffer& dst) override;
  void run_mask_despeckle(const Buffer& src, const DespeckleParams& p, Buffer& dst) override;

  // --- Y-D plane and scale-adaptive filter ---
  void run_yd_histogram(const Buffer& disparity, const ImageShape& image, const Buffer& row_limits,
                        const YdPlaneShape& plane, Buffer& histogram) override;
  void run_scale_adaptive_filter(const Buffer& histogram, const Buffer& taps, size_t tap_words,
                                 const YdPlaneShape& plane, Buffer& psi, Buffer& psi_hat) override;

 private:
  const vk::ComputePipeline& pipeline(const vk::PipelineDesc& desc);
  // A host-visible buffer holding `bytes` of `data`, alive until the frame completes.
  const vk::DeviceBuffer& constants(const void* data, size_t bytes);

  std::unique_ptr<vk::Instance> instance_;
  std::unique_ptr<vk::Device> device_;
  std::unique_ptr<vk::MemoryAllocator> allocator_;
  std::unique_ptr<vk::PipelineCache> cache_;
  std::unique_ptr<vk::CommandRecorder> recorder_;
  std::map<std::string, std::unique_ptr<vk::ComputePipeline>> pipelines_;
  std::unique_ptr<Buffer> rdsf_rects_;  // the 492 rectangles as rdsf_score reads them, made once
  bool staging_ = false;
  uint32_t local_size_ = 64;
};


}  // namespace vkp
