// The kernel set every detector is built from, behind one interface with two implementations:
// CpuBackend (kernels_cpu/, the reference) and VulkanBackend (host/, the compute shaders).
//
// Buffers live on the backend's device. A frame's work is recorded into the Frame that
// begin_frame() returns and runs at its submit():
//
//   Frame f = backend.begin_frame();
//   backend.depth_quantize(depth, bins, params);   // recorded into f
//   std::vector<KernelTime> times = f.submit();     // or: PendingFrame p = f.submit_async(); ...; p.wait();
//
// On Vulkan a frame is one command buffer in one queue submission, with the barriers between
// kernels inserted for you; on the CPU each kernel runs when it is recorded. Upload the inputs
// before recording the kernels that read them, and download results after the frame completes.
// A Frame destroyed unsubmitted (an exception between begin_frame and submit) drops what it
// recorded and leaves the backend ready for the next frame. One frame at a time: begin_frame()
// while a submitted frame is still running waits for it first.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <vkpeople/detections.hpp>

#include "engine/kernels/background_kernels.h"
#include "engine/kernels/block_matching.h"
#include "engine/kernels/census.h"
#include "engine/kernels/depth_binning.h"
#include "engine/kernels/depth_slice_layout.h"
#include "engine/kernels/image_layout.h"
#include "engine/kernels/integral_histogram.h"
#include "engine/kernels/kernel_list.h"
#include "engine/kernels/plan_view_layout.h"
#include "engine/kernels/rdsf_kernels.h"
#include "engine/kernels/segment_kernels.h"
#include "engine/kernels/sgm_volumes.h"
#include "engine/kernels/template_layout.h"
#include "engine/kernels/thermal_layout.h"
#include "engine/kernels/yd_plane_layout.h"

namespace vkp {

class Buffer {
 public:
  virtual ~Buffer() = default;
  virtual size_t size() const = 0;
};

struct DeviceInfo {
  std::string name;         // "cpu" or the Vulkan device name
  std::string description;  // what goes in outputs' "backend" field
};

// What a backend holds right now: a long run checks that it stops growing after warm-up.
struct BackendUsage {
  int64_t buffers = 0;               // live buffers made by create_buffer (CPU backend)
  int64_t buffer_bytes = 0;          // their bytes (CPU backend)
  int64_t device_objects = 0;        // live Vulkan objects of the backend's device (buffers included)
  int64_t pipeline_cache_bytes = 0;  // the pipeline cache's data (Vulkan backend)

  BackendUsage& operator+=(const BackendUsage& o) {
    buffers += o.buffers;
    buffer_bytes += o.buffer_bytes;
    device_objects += o.device_objects;
    pipeline_cache_bytes += o.pipeline_cache_bytes;
    return *this;
  }
};

class Backend;
class PendingFrame;

// The frame being recorded on a backend (see the top of this file). Move-only.
class [[nodiscard]] Frame {
 public:
  Frame(Frame&& other) noexcept : backend_(other.backend_) { other.backend_ = nullptr; }
  Frame& operator=(Frame&&) = delete;
  Frame(const Frame&) = delete;
  ~Frame();

  // Runs the recorded work, waits for it, and returns each kernel's device time.
  std::vector<KernelTime> submit();
  // Starts the recorded work and returns at once; PendingFrame::wait() gives the times.
  PendingFrame submit_async();

 private:
  friend class Backend;
  explicit Frame(Backend& backend) : backend_(&backend) {}
  Backend* backend_;
};

// A submitted frame still running on the device. Move-only; destroying it waits for the frame.
class [[nodiscard]] PendingFrame {
 public:
  PendingFrame(PendingFrame&& other) noexcept : backend_(other.backend_) { other.backend_ = nullptr; }
  PendingFrame& operator=(PendingFrame&&) = delete;
  PendingFrame(const PendingFrame&) = delete;
  ~PendingFrame();

  // Waits for the frame and returns each kernel's device time (once; later calls return {}).
  std::vector<KernelTime> wait();

 private:
  friend class Frame;
  explicit PendingFrame(Backend& backend) : backend_(&backend) {}
  Backend* backend_;
};

// Kernels are non-virtual: each checks its arguments once, here, and then hands them to the
// implementation's run_* so that both backends reject the same bad calls with the same message.
class Backend {
 public:
  virtual ~Backend() = default;

  virtual DeviceInfo device() const = 0;
  virtual BackendUsage usage() const = 0;

  virtual std::unique_ptr<Buffer> create_buffer(size_t bytes) = 0;
  // Host -> device; takes effect before any kernel recorded after it.
  void upload(Buffer& dst, const void* src, size_t bytes, size_t offset = 0);
  // Device -> host; call outside a frame (after submit()).
  void download(const Buffer& src, void* dst, size_t bytes, size_t offset = 0);

  // Opens the frame that the kernels called until its submit() record into.
  Frame begin_frame();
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

  // The RDSF trainer's exhaustive search (engine/kernels/rdsf_kernels.h has the layouts):
  // every listed rectangle pair's bin code for the samples of one q block, once per boost...
  // kernels_cpu/rdsf_pair_bins.h
  void rdsf_pair_bins(const Buffer& q, const Buffer& pairs, const Buffer& labels, Buffer& codes,
                      const rdsf::PairBinsParams& params);
  // ... and, every round, each pair's weighted histogram of its codes. kernels_cpu/rdsf_bin_weights.h
  void rdsf_bin_weights(const Buffer& codes, const Buffer& weights, Buffer& sums, const rdsf::BinWeightsParams& params);

  // dst[0, bytes) = src[0, bytes), bytes a multiple of 4: the device's memory bandwidth
  // yardstick for benchmarks.
  void copy_buffer(const Buffer& src, Buffer& dst, size_t bytes);

  // --- stereo: census transform and semi-global matching ---
  // image (8-bit grey, shape.pixels() bytes padded to a word: gray_bytes) -> codes (census_bytes:
  // two uint32 per pixel, pixel p = y*width + x at words 2p and 2p+1). Bit k of the 62-bit code
  // (bits 0..31 in word 2p, 32..61 in word 2p+1, bits 62-63 zero) is 1 when the k-th neighbour of
  // the 9x7 window (row-major from (x-4, y-3), centre skipped) is strictly darker than the centre;
  // coordinates outside the image are clamped to its edge. engine/kernels/census.h,
  // kernels_cpu/census_transform.h
  void census_transform(const Buffer& image, Buffer& codes, const ImageShape& shape);

  // Semi-global matching in three kernels over the volumes of engine/kernels/sgm_volumes.h
  // (index (y*width + x)*disparities + d; disparities a multiple of 4):
  // census codes of both views -> cost (uint8 Hamming distances, sgm_cost_bytes).
  // kernels_cpu/sgm_cost.h
  void sgm_cost(const Buffer& census_left, const Buffer& census_right, Buffer& cost, const SgmCostParams& params);
  // cost -> sum (uint16, sgm_sum_bytes) of the path costs along params.paths directions.
  // kernels_cpu/sgm_aggregate.h
  void sgm_aggregate(const Buffer& cost, Buffer& sum, const SgmAggregateParams& params);
  // sum -> left-view and (unless right is nullptr) right-view disparity maps (uint16,
  // disparity_bytes each). kernels_cpu/sgm_select.h
  void sgm_select(const Buffer& sum, Buffer& left, Buffer* right, const SgmSelectParams& params);

  // --- stereo: block matching, left-right check, disparity to depth ---
  // image (8-bit grey, gray_bytes) -> filtered (gray_bytes): OpenCV StereoBM's x-Sobel prefilter,
  // clamp(Sx, -cap, cap) + cap with Sx = I(x+1,y-1) + 2 I(x+1,y) + I(x+1,y+1) - (the same at
  // x-1), coordinates clamped to the image; cap in 1..kMaxPrefilterCap. The SAD cost's input.
  // kernels_cpu/stereo_prefilter.h
  void stereo_prefilter(const Buffer& image, Buffer& filtered, const ImageShape& shape, int cap);

  // Block matching of a rectified pair -> disparity (disparity_bytes: uint16 = 16 d, 0 = none).
  // left/right are the prefiltered views (Sad, gray_bytes) or their census codes (Census,
  // census_bytes). mask (gray_bytes, nonzero = compute) or nullptr for the whole frame; pixels
  // outside it get 0. engine/kernels/block_matching.h, kernels_cpu/block_match.h
  void block_match(const Buffer& left, const Buffer& right, const Buffer* mask, Buffer& disparity,
                   const BlockMatchParams& params);

  // left (disparity of the left view) + right (of the right view, same shape) -> out: left with
  // every pixel set to 0 whose match does not come back: with v = left[y][x] != 0 and
  // xr = x - (v + 8) / 16, out = v when 0 <= xr, r = right[y][xr] != 0 and |v - r| <= max_diff16
  // (1/16 px), else 0. out may not alias an input. kernels_cpu/disparity_lr_check.h
  void disparity_lr_check(const Buffer& left, const Buffer& right, Buffer& out, const ImageShape& shape,
                          int max_diff16 = kDefaultLrMaxDiff16);

  // disparity (uint16, 16 d) -> depth (float metres per pixel): z = fx_baseline * 16 / v, 0 where
  // v = 0. kernels_cpu/disparity_to_depth.h
  void disparity_to_depth(const Buffer& disparity, Buffer& depth, const DisparityToDepthParams& params);

  // --- background model and foreground masks ---
  // image (p.channels bytes per pixel, background_image_bytes) against the model state
  // (background_state_bytes) -> labels (kLabelBackground/Shadow/Foreground, gray_bytes).
  // kernels_cpu/background_classify.h
  void background_classify(const Buffer& image, const Buffer& state, const BackgroundKernelParams& p, Buffer& labels);
  // The state learns from image, at alpha_fg where labels is not background. In place.
  // kernels_cpu/background_update.h
  void background_update(const Buffer& image, const Buffer& labels, const BackgroundKernelParams& p, Buffer& state);
  // One pass (rows or columns) of binary erosion/dilation of the kLabelForeground pixels of src
  // into dst (gray_bytes each; src and dst must differ). kernels_cpu/mask_morphology.h
  void mask_morphology(const Buffer& src, const MorphologyParams& p, Buffer& dst);
  // Foreground pixels with too few foreground neighbours cleared, src -> dst (gray_bytes each,
  // different buffers). kernels_cpu/mask_despeckle.h
  void mask_despeckle(const Buffer& src, const DespeckleParams& p, Buffer& dst);

  // --- Y-D plane and scale-adaptive filter ---
  // Seed 002's Y-D plane (engine/kernels/yd_plane_layout.h: one row of plane.columns cells per
  // disparity bin). disparity (uint16, disparity_bytes) -> histogram (uint32 counts P(y, d),
  // plane.bytes()) of the pixels at or below each bin's row limit (row_limits: plane.bins int32,
  // yd_row_limits). plane.columns must equal image.width. kernels_cpu/yd_histogram.h
  void yd_histogram(const Buffer& disparity, const ImageShape& image, const Buffer& row_limits,
                    const YdPlaneShape& plane, Buffer& histogram);
  // histogram -> psi (float, filtered in disparity, eq. 14) -> psi_hat (float, then in columns,
  // eq. 16), with the taps table of scale_adaptive_taps (tap_words uint32). kernels_cpu/scale_adaptive_filter.h
  void scale_adaptive_filter(const Buffer& histogram, const Buffer& taps, size_t tap_words, const YdPlaneShape& plane,
                             Buffer& psi, Buffer& psi_hat);

  // --- plan-view density image ---
  // Seed 004's weighted density of depth readings on the floor grid (engine/kernels/plan_view_layout.h):
  // depth (float metres, params.image.pixels()) -> density (uint32 per cell, params.grid.bytes()),
  // cleared and summed. kernels_cpu/plan_view_density.h
  void plan_view_density(const Buffer& depth, const PlanViewParams& params, Buffer& density);

  // --- depth slices ---
  // Seed 003's conversion (eq. 1; engine/kernels/depth_slice_layout.h): depth (float metres,
  // params.image.pixels()) -> codes (uint8 per pixel, gray_bytes, padding 0).
  // kernels_cpu/depth_slice_codes.h
  void depth_slice_codes(const Buffer& depth, Buffer& codes, const DepthSliceParams& params);
  // codes -> histogram (kSliceBins uint32, cleared and counted; code 0 in bin 0).
  // kernels_cpu/slice_histogram.h
  void slice_histogram(const Buffer& codes, const ImageShape& image, Buffer& histogram);
  // codes + up to kMaxSlices slices -> masks (uint32 per pixel, slice_mask_bytes): bit k set when
  // the code lies in slices[k], code 0 in none. kernels_cpu/slice_masks.h
  void slice_masks(const Buffer& codes, const ImageShape& image, std::span<const SliceRange> slices, Buffer& masks);

  // --- gradient templates and asc descriptors (engine/kernels/template_layout.h) ---
  // image (8-bit grey, gray_bytes) -> vertical, horizontal (edge_plane_bytes each): the gradient
  // magnitude split by orientation, near mask's pixels only (gray_bytes, nonzero = foreground;
  // nullptr: everywhere). kernels_cpu/edge_gradients.h
  void edge_gradients(const Buffer& image, const Buffer* mask, Buffer& vertical, Buffer& horizontal,
                      const ImageShape& shape);
  // plane (gray_bytes or edge_plane_bytes, as params.input says) -> integral (integral_image_bytes).
  // kernels_cpu/integral_image.h
  void integral_image(const Buffer& plane, Buffer& integral, const IntegralImageParams& params);
  // Every window's best template correlation and, inside the cascade's band, its asc codebook
  // kinds: windows (params.windows TemplateWindow), templates (pack_templates), codebook
  // (pack_codebook) -> scores (params.windows TemplateScore). kernels_cpu/template_scores.h
  void template_scores(const Buffer& gradient_integral, const Buffer& mask_integral, const Buffer& horizontal,
                       const Buffer& windows, const Buffer& templates, const Buffer& codebook,
                       const TemplateScoreParams& params, Buffer& scores);

  // --- thermal filter bank (engine/kernels/thermal_layout.h) ---
  // image (uint16 per pixel, thermal_image_bytes) through bank (params.filters ThermalFilter) ->
  // response (float per pixel, thermal_response_bytes). kernels_cpu/thermal_filter.h
  void thermal_filter(const Buffer& image, const Buffer& bank, const ThermalFilterParams& params, Buffer& response);

  // --- stereo segments, seed 002 sec. 3.2 (engine/kernels/segment_kernels.h) ---
  // Floor removal before the Y-D plane: disparity (uint16, disparity_bytes) -> out (the same
  // layout), every pixel whose 3D point lies less than the params' height above the floor set to
  // 0 (the test is written without a divide, so both backends keep the same pixels). out may not
  // alias disparity. kernels_cpu/disparity_floor_cut.h
  void disparity_floor_cut(const Buffer& disparity, const DisparityFloorCutParams& params, Buffer& out);
  // The segment cut-out of eqs. 29-30 for all of a frame's segments at once: disparity + segments
  // (params.segments SegmentBox) -> labels (uint16 per pixel, segment_label_bytes: 1 + the first
  // segment whose columns and value range hold the pixel, 0 for none) and rest (disparity with the
  // labelled pixels set to 0). labels and rest are buffers of their own. kernels_cpu/disparity_segment_cut.h
  void disparity_segment_cut(const Buffer& disparity, const Buffer& segments, const DisparitySegmentCutParams& params,
                             Buffer& labels, Buffer& rest);

 protected:
  virtual void run_upload(Buffer& dst, const void* src, size_t bytes, size_t offset) = 0;
  virtual void run_download(const Buffer& src, void* dst, size_t bytes, size_t offset) = 0;
  virtual void run_begin_frame() = 0;
  // Starts the recorded work; run_wait() waits for it and returns its times.
  virtual void run_submit() = 0;
  virtual std::vector<KernelTime> run_wait() = 0;
  // Drops what the open frame recorded; must not throw.
  virtual void run_abort_frame() noexcept = 0;
  // One pure virtual run_<kernel> per kernel of engine/kernels/kernel_list.h, called by the
  // public method of the same name once its arguments are checked.
  VKP_KERNELS(VKP_KERNEL_RUN_PURE)

 private:
  friend class Frame;
  friend class PendingFrame;
  void require_frame(const char* kernel) const;
  void finish_pending();
  bool in_frame_ = false;
  bool pending_ = false;  // a submitted frame whose PendingFrame has not waited yet
};

}  // namespace vkp
