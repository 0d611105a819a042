// Seed 003's people detector as built: depth converted to 8-bit codes, their histogram and the
// masks of its slices on the backend (depth_slice_codes, slice_histogram, slice_masks); the
// slices, the regions and the head-shoulder template fitted by RPROP over each region's contour
// distance transform on the host.
#pragma once
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include <vkpeople/detections.hpp>
#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "engine/kernels/backend.h"
#include "engine/slices/slice_regions.h"
#include "engine/slices/slices_model.h"
#include "engine/slices/template_fit.h"

namespace vkp::slices {

// A region and what the template fits made of it.
struct Candidate {
  Region region;
  // Image coordinates, one per start, lowest error first; empty when the rules dropped the
  // region (or it has no contour).
  std::vector<FitResult> fits;
  double pixels_per_metre = 0;
  // 1 - the lowest fit error; -inf unfitted.
  double score() const { return fits.empty() ? -std::numeric_limits<double>::infinity() : 1 - fits.front().error; }
};

// What the backend computes for a frame.
struct SliceImages {
  std::vector<uint32_t> histogram;  // kSliceBins counts
  std::vector<SliceRange> slices;
  cv::Mat codes;  // CV_8U
  cv::Mat masks;  // CV_32S slice bits
};

struct FrameResult {
  SliceImages images;
  std::vector<Candidate> candidates;
  std::vector<Detection> detections;  // candidates scored above 1 - max_error, best first
  std::vector<KernelTime> kernel_times;
};

struct DetectorOptions {
  std::optional<double> min_score;  // report candidates above this, not above 1 - max_error
};

// The backend's part: codes and histogram in one submission, the slices on the host, their masks
// in a second. Keeps its buffers from one frame to the next.
class SliceKernels {
 public:
  explicit SliceKernels(Backend& backend) : backend_(backend) {}
  SliceImages run(const DepthFrame& depth, const SliceParams& params, std::vector<KernelTime>* times);

 private:
  Backend& backend_;
  std::unique_ptr<Buffer> depth_, codes_, histogram_, masks_;
};

// The template fitted to one region (rules not checked).
Candidate fit_region(Region region, const DepthFrame& depth, const FitParams& fit);

// The host part: regions of the slice images, each kept one fitted.
std::vector<Candidate> candidates_of(const DepthFrame& depth, const FloorPlane& floor, const SliceImages& images,
                                     const Model& model);

// One fit of a candidate as a detection: its head on the image, the person's top and its floor
// point, score 1 - the fit's error.
Detection detection_of(const Candidate& c, const FitResult& fit, const DepthFrame& depth, const FloorPlane& floor);

// Detections sorted best first, each dropped whose floor point is within min_separation_m of a
// better one's: one person's body cut into two regions gives one detection.
std::vector<Detection> suppress_neighbours(std::vector<Detection> best_first, const FloorPlane& floor,
                                           double min_separation_m);

class Detector {
 public:
  using Options = DetectorOptions;
  // Throws Error "slices model: ..." when the model is out of range.
  Detector(Backend& backend, Model model, DetectorOptions options = {});

  const Model& model() const { return model_; }
  double detection_threshold() const { return 1 - model_.max_error; }
  // depth.camera must be set.
  FrameResult detect(const DepthFrame& depth, const FloorPlane& floor);

 private:
  Model model_;
  DetectorOptions options_;
  SliceKernels kernels_;
};

}  // namespace vkp::slices
