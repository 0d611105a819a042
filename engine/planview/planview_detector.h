// Seed 004's people detector as built: the weighted plan-view density image on the backend
// (plan_view_density), its blobs of a person's size on the host, each blob's points seen on a
// vertical plane facing the camera, the head-and-shoulder silhouette, its Fourier descriptors and
// the three-class SVM (negative, frontal, profile).
#pragma once
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vkpeople/detections.hpp>
#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "engine/kernels/backend.h"
#include "engine/kernels/plan_view_layout.h"
#include "engine/planview/planview_model.h"

namespace vkp::planview {

// One blob and what the detector made of it.
struct Candidate {
  Blob blob;
  Eigen::Vector3d floor_point = Eigen::Vector3d::Zero();  // camera frame: the blob's centroid on the floor
  Eigen::Vector3d center = Eigen::Vector3d::Zero();       // camera frame: half the shape's top above floor_point
  ImageBox box;                                           // the image box of its readings
  int readings = 0;                                       // depth pixels that landed in it
  Silhouette silhouette;
  std::vector<double> features;  // Fourier descriptors, unscaled; empty without a silhouette
  int label = kNegative;         // the SVM's class
  int person_class = kFrontal;   // the person class that gives the score
  double score = -std::numeric_limits<double>::infinity();  // Model::person_score; -inf without features
};

struct FrameResult {
  PlanViewParams params;
  cv::Mat density;  // CV_32F, square metres of surface per cell (params.grid)
  std::vector<Candidate> candidates;
  std::vector<Detection> detections;  // the candidates scored above the threshold, best first
  std::vector<KernelTime> kernel_times;
};

struct DetectorOptions {
  std::optional<double> min_score;  // report candidates above this, not above the model's detection_threshold
};

// The kernel's parameters for a frame: its camera, its floor, the model's density settings.
// Throws Error naming the frame when it has no camera.
PlanViewParams density_params(const DepthFrame& depth, const FloorPlane& floor, const DensityParams& density);

// The density image of frames on a backend (plan_view_density in a frame of its own), keeping
// its buffers from one frame to the next.
class DensityImage {
 public:
  explicit DensityImage(Backend& backend) : backend_(backend) {}
  // Counts per cell (params.grid), and the kernels' times.
  std::vector<uint32_t> counts(const DepthFrame& depth, const PlanViewParams& params, std::vector<KernelTime>* times);
  // The same as square metres of surface per cell: rows x columns CV_32F.
  cv::Mat compute(const DepthFrame& depth, const PlanViewParams& params, std::vector<KernelTime>* times = nullptr);

 private:
  Backend& backend_;
  std::unique_ptr<Buffer> depth_, density_;
};

class Detector {
 public:
  using Options = DetectorOptions;
  // Throws Error "planview model: ..." when the model is incomplete.
  Detector(Backend& backend, Model model, DetectorOptions options = {});

  const Model& model() const { return model_; }
  double detection_threshold() const { return model_.detection_threshold; }
  // The density image on the backend, then the blobs and their classification on the host.
  // depth.camera must be set.
  FrameResult detect(const DepthFrame& depth, const FloorPlane& floor);

 private:
  Model model_;
  DetectorOptions options_;
  DensityImage density_;
};

// The candidates of a frame from its density image (host part of Detector::detect; the trainer
// calls it with a model whose SVM may be empty, scoring nothing).
std::vector<Candidate> candidates_of(const DepthFrame& depth, const PlanViewParams& params, const cv::Mat& density,
                                     const Model& model, bool classify);

}  // namespace vkp::planview
