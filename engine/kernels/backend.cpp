#include "engine/kernels/backend.h"

#include <limits>
#include <string>

#include "engine/core/error.h"
#include "engine/kernels/backend_checks.h"

namespace vkp {

using checks::check_image_shape;
using checks::require_bytes;

namespace {

// Invocation counts travel as uint32 in push constants.
void check_invocations(size_t n, const std::string& kernel) {
  require(n <= std::numeric_limits<uint32_t>::max(), kernel + ": " + std::to_string(n) + " invocations exceed 2^32");
}

void check_shape(const IntegralHistogramShape& s, const std::string& kernel) {
  check_image_shape({s.width, s.height}, kernel);
  require(s.bins >= 1 && s.bins <= DepthBinning::kMaxBins,
          kernel + ": bins must be in [1, " + std::to_string(DepthBinning::kMaxBins) + "]");
  require(s.step >= 1 && s.step <= IntegralHistogramShape::kMaxStep,
          kernel + ": step must be in [1, " + std::to_string(IntegralHistogramShape::kMaxStep) + "], got " +
              std::to_string(s.step));
  check_invocations(s.words(), kernel);
}

}  // namespace

void Backend::upload(Buffer& dst, const void* src, size_t bytes, size_t offset) {
  require_bytes(dst, bytes, "upload", offset);
  run_upload(dst, src, bytes, offset);
}

void Backend::download(const Buffer& src, void* dst, size_t bytes, size_t offset) {
  require(!in_frame_, "download: called while a frame is being recorded (call submit first)");
  finish_pending();
  require_bytes(src, bytes, "download", offset);
  run_download(src, dst, bytes, offset);
}

Frame Backend::begin_frame() {
  require(!in_frame_, "begin_frame: a frame is already being recorded");
  finish_pending();
  run_begin_frame();
  in_frame_ = true;
  return Frame(*this);
}

void Backend::finish_pending() {
  if (!pending_) return;
  pending_ = false;
  run_wait();
}

Frame::~Frame() {
  if (backend_ == nullptr) return;
  backend_->in_frame_ = false;
  backend_->run_abort_frame();
}

std::vector<KernelTime> Frame::submit() { return submit_async().wait(); }

PendingFrame Frame::submit_async() {
  require(backend_ != nullptr, "Frame::submit: the frame was already submitted");
  Backend& b = *backend_;
  backend_ = nullptr;
  b.in_frame_ = false;
  try {
    b.run_submit();
  } catch (...) {
    b.run_abort_frame();
    throw;
  }
  b.pending_ = true;
  return PendingFrame(b);
}

PendingFrame::~PendingFrame() {
  if (backend_ == nullptr) return;
  try {
    wait();
  } catch (...) {
    // A destructor must not throw; the device error shows again at the backend's next call.
  }
}

std::vector<KernelTime> PendingFrame::wait() {
  if (backend_ == nullptr) return {};
  Backend& b = *backend_;
  backend_ = nullptr;
  if (!b.pending_) return {};
  b.pending_ = false;
  return b.run_wait();
}

void Backend::require_frame(const char* kernel) const {
  require(in_frame_, std::string(kernel) + ": recorded outside a frame (call begin_frame first)");
}

void Backend::depth_quantize(const Buffer& depth, Buffer& bins, const DepthQuantizeParams& p) {
  require_frame("depth_quantize");
  p.binning.validate();
  require(p.pixels > 0, "depth_quantize: pixel count must be positive");
  require_bytes(depth, static_cast<size_t>(p.pixels) * sizeof(float), "depth_quantize depth");
  require_bytes(bins, depth_bins_bytes(p.pixels), "depth_quantize bins");
  run_depth_quantize(depth, bins, p);
}

void Backend::integral_histogram(const Buffer& bins, Buffer& integral, const IntegralHistogramShape& shape) {
  require_frame("integral_histogram");
  check_shape(shape, "integral_histogram");
  require_bytes(bins, depth_bins_bytes(static_cast<size_t>(shape.width) * shape.height), "integral_histogram bins");
  require_bytes(integral, shape.bytes(), "integral_histogram output");
  run_integral_histogram(bins, integral, shape);
}

void Backend::rect_histogram(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& rects,
                             int count, Buffer& counts) {
  require_frame("rect_histogram");
  check_shape(shape, "rect_histogram");
  require(count >= 0, "rect_histogram: negative rectangle count");
  check_invocations(static_cast<size_t>(count) * shape.bins, "rect_histogram");
  require_bytes(integral, shape.bytes(), "rect_histogram integral");
  require_bytes(rects, static_cast<size_t>(count) * sizeof(PixelRect), "rect_histogram rects");
  require_bytes(counts, static_cast<size_t>(count) * shape.bins * sizeof(uint32_t), "rect_histogram counts");
  if (count > 0) run_rect_histogram(integral, shape, rects, count, counts);
}

void Backend::rdsf_score(const Buffer& integral, const IntegralHistogramShape& shape, const Buffer& windows,
                         const Buffer& weak, const rdsf::ScoreParams& p, Buffer& scores) {
  require_frame("rdsf_score");
  check_shape(shape, "rdsf_score");
  require(p.windows >= 0 && p.weak >= 0, "rdsf_score: negative window or weak-classifier count");
  require(p.lut_bins >= 2 && p.lut_bins <= 1024, "rdsf_score: lut_bins must be in 2..1024");
  check_invocations(static_cast<size_t>(p.windows) * 1024, "rdsf_score");
  require_bytes(integral, shape.bytes(), "rdsf_score integral");
  require_bytes(windows, static_cast<size_t>(p.windows) * sizeof(rdsf::WindowCells), "rdsf_score windows");
  require_bytes(weak, static_cast<size_t>(p.weak) * rdsf::packed_stride(p.lut_bins) * 4, "rdsf_score model");
  require_bytes(scores, static_cast<size_t>(p.windows) * sizeof(rdsf::WindowScore), "rdsf_score scores");
  if (p.windows > 0) run_rdsf_score(integral, shape, windows, weak, p, scores);
}

void Backend::copy_buffer(const Buffer& src, Buffer& dst, size_t bytes) {
  require_frame("copy_buffer");
  require(bytes % 4 == 0, "copy_buffer: byte count must be a multiple of 4, got " + std::to_string(bytes));
  check_invocations(bytes / 4, "copy_buffer");
  require_bytes(src, bytes, "copy_buffer source");
  require_bytes(dst, bytes, "copy_buffer destination");
  if (bytes > 0) run_copy_buffer(src, dst, bytes);
}

}  // namespace vkp
