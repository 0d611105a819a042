// The kernel set every detector is built from, behind one interface with two implementations:
// CpuBackend (kernels_cpu/, the reference) and VulkanBackend (host/, the compute shaders).
//
// Buffers live on the backend's device. A frame's work is recorded between begin_frame() and
// submit(): on Vulkan that is one command buffer in one queue submission, with the barriers
// between kernels inserted for you; on the CPU each kernel runs when it is recorded. Upload the
// inputs before recording the kernels that read them, and download results after submit().
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/depth_binning.h"
#include "engine/integral_histogram.h"
#include "engine/rdsf/rdsf_window.h"
#include "engine/stereo/stereo_buffers.h"

namespace vkp {

class Buffer {
 public:
  virtual ~Buffer() = default;
  virtual size_t size() const = 0;
};

// Device time of one kernel of the last submitted frame.
struct KernelTime {
  std::string kernel;
  double ms = 0;
};

struct DeviceInfo {
  std::string name;         // "cpu" or the Vulkan device name
  std::string description;  // what goes in outputs' "backend" field
};

struct DepthQuantizeParams {
  int pixels = 0;           // depth buffer holds this many floats (metres)
  DepthBinning binning;
};

// Kernels are non-virtual: each checks its arguments once, here, and then hands them to the
// implementation's run_* so that both backends reject the same bad calls with the same message.
class Backend {
 public:
  virtual ~Backend() = default;

  virtual DeviceInfo device() const = 0;

  virtual std::unique_ptr<Buffer> create_buffer(size_t bytes) = 0;
  // Host -> device; takes effect before any kernel recorded after it.
  void upload(Buffer& dst, const void* src, size_t bytes, size_t offset = 0);
  // Device -> host; call outside a frame (after submit()).
  void download(const Buffer& src, void* dst, size_t bytes, size_t offset = 0);

  void begin_frame();
  // Runs the recorded work, waits for it, and returns each kernel's device time.
  std::vector<KernelTime> submit();
  bool in_frame() const { return in_frame_; }

  // --- kernels (each documented at its CPU reference in kernels_cpu/) ---

  // depth (float metres, params.pixels) -> bins (uint8 per pixel, padded with kNoBin to a
  // multiple of 4 bytes). kernels_cpu/depth_quantize.h
  void depth_quantize(const Buffer& depth, Buffer& bins, const DepthQuantizeParams& params);

  // bins (as depth_quantize writes them) -> integral histogram (IntegralHistogramShape layout).
  // kernels_cpu/integral_histogram.h
  void integral_histogram(const Buffer& bins, Buffer& integral, const IntegralHistogramShape& shape);

  // For each of `count` PixelRects in rects: its bin counts (count x bins uint32) in counts,
  // rectangles clipped to the image. kernels_cpu/rect_histogram.h
  void rect_histogram(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& rects, int count,
                      Buffer& counts);

  // Scores params.windows RDSF windows (rdsf::WindowCells) with a packed model
  // (rdsf::pack_weak_classifiers) into rdsf::WindowScore each. kernels_cpu/rdsf_score.h
  void rdsf_score(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& windows,
                  const Buffer& weak, const rdsf::ScoreParams& params, Buffer& scores);

  // dst[0, bytes) = src[0, bytes), bytes a multiple of 4: the device's memory bandwidth
  // yardstick for benchmarks.
  void copy_buffer(const Buffer& src, Buffer& dst, size_t bytes);

  // --- stereo: census transform and semi-global matching ---
  // --- end stereo: census transform and semi-global matching ---

  // --- stereo: block matching, left-right check, disparity to depth ---
  // --- end stereo: block matching, left-right check, disparity to depth ---

  // --- background model and foreground masks ---
  // --- end background model and foreground masks ---

  // --- Y-D plane and scale-adaptive filter ---
  // --- end Y-D plane and scale-adaptive filter ---

 protected:
  virtual void run_upload(Buffer& dst, const void* src, size_t bytes, size_t offset) = 0;
  virtual void run_download(const Buffer& src, void* dst, size_t bytes, size_t offset) = 0;
  virtual void run_begin_frame() = 0;
  virtual std::vector<KernelTime> run_submit() = 0;
  virtual void run_depth_quantize(const Buffer& depth, Buffer& bins, const DepthQuantizeParams& params) = 0;
  virtual void run_integral_histogram(const Buffer& bins, Buffer& integral, const IntegralHistogramShape& shape) = 0;
  virtual void run_rect_histogram(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& rects,
                                  int count, Buffer& counts) = 0;
  virtual void run_rdsf_score(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& windows,
                              const Buffer& weak, const rdsf::ScoreParams& params, Buffer& scores) = 0;
  virtual void run_copy_buffer(const Buffer& src, Buffer& dst, size_t bytes) = 0;

  // --- stereo: census transform and semi-global matching ---
  // --- end stereo: census transform and semi-global matching ---

  // --- stereo: block matching, left-right check, disparity to depth ---
  // --- end stereo: block matching, left-right check, disparity to depth ---

  // --- background model and foreground masks ---
  // --- end background model and foreground masks ---

  // --- Y-D plane and scale-adaptive filter ---
  // --- end Y-D plane and scale-adaptive filter ---

 private:
  void require_frame(const char* kernel) const;
  bool in_frame_ = false;
};

// Bytes the bins buffer of `pixels` pixels occupies: one byte each, rounded up to 4.
inline size_t depth_bins_bytes(size_t pixels) { return (pixels + 3) / 4 * 4; }

}  // namespace vkp
