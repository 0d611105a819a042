// The reference backend: every kernel of engine/backend.h on the host, run as it is recorded.
#pragma once
#include <vector>

#include "engine/backend.h"

namespace vkp {

class CpuBackend final : public Backend {
 public:
  DeviceInfo device() const override;
  std::unique_ptr<Buffer> create_buffer(size_t bytes) override;

 protected:
  void run_upload(Buffer& dst, const void* src, size_t bytes, size_t offset) override;
  void run_download(const Buffer& src, void* dst, size_t bytes, size_t offset) override;
  void run_begin_frame() override;
  std::vector<KernelTime> run_submit() override;
  void run_depth_quantize(const Buffer& depth, Buffer& bins, const DepthQuantizeParams& params) override;
  void run_integral_histogram(const Buffer& bins, Buffer& integral, const IntegralHistogramShape& shape) override;
  void run_rect_histogram(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& rects, int count,
                          Buffer& counts) override;
  void run_rdsf_score(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& windows,
                      const Buffer& weak, const rdsf::ScoreParams& params, Buffer& scores) override;
  void run_copy_buffer(const Buffer& src, Buffer& dst, size_t bytes) override;

  // --- stereo: census transform and semi-global matching ---
  // --- end stereo: census transform and semi-global matching ---

  // --- stereo: block matching, left-right check, disparity to depth ---
  // --- end stereo: block matching, left-right check, disparity to depth ---

  // --- background model and foreground masks ---
  // --- end background model and foreground masks ---

  // --- Y-D plane and scale-adaptive filter ---
  // --- end Y-D plane and scale-adaptive filter ---

 private:
  // Runs one kernel now and records its wall time under its name.
  template <class F>
  void timed(const char* kernel, F&& run);

  std::vector<KernelTime> times_;
};

}  // namespace vkp
