// Seed 000's people detector as built (METHODS.md A): subtraction stereo (background subtraction
// on both views, block matching of the foreground), one adaptive window per foreground pixel on a
// stride, and per window on the backend the accumulated-gradient correlation R (of the
// foreground's gradients: the seed applies every step after subtraction stereo to the foreground
// only) against the pose templates and, inside the cascade's band, the asc codebook count (edge_gradients,
// integral_image, template_scores in one submission); the cascade, the mean-shift of the positive
// windows and each person's 3D point from the median disparity of its foreground on the host.
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include <vkpeople/detections.hpp>
#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "engine/kernels/backend.h"
#include "engine/stereo/subtraction_stereo.h"
#include "engine/template_asc/adaptive_windows.h"
#include "engine/template_asc/template_model.h"

namespace vkp::tmpl {

// Where the windows come from: the subtraction-stereo scan (the seed's proposal) or the full
// multi-scale scan (Table 1's comparison rows).
enum class Scan { Foreground, Full };
// Which classifier decides: the cascade of both (the seed's proposal), or one alone.
enum class Classifier { Both, TemplateOnly, AscOnly };

struct DetectorOptions {
  Scan scan = Scan::Foreground;
  Classifier classifier = Classifier::Both;
  int max_disparity = 32;           // block matching's candidates, pixels (a multiple of 16 for the matcher)
  std::optional<double> min_score;  // report clusters of more windows than this, not of min_support
};

struct WindowResult {
  ScanWindow window;
  TemplateScore score;
  bool positive = false;
};

// Boxes (detections and windows) in the views' pixels; the stereo result at the model's
// decimation.
struct FrameResult {
  SubtractionResult stereo;
  std::vector<WindowResult> windows;
  std::vector<Detection> detections;
  std::vector<KernelTime> kernel_times;
};

// The kernels' part of a frame: gradients of the left view, the integral images and every
// window's scores, in one submission. Keeps its buffers from one frame to the next.
class TemplateKernels {
 public:
  // templates: pack_templates; codebook: pack_codebook. Both go to the device once, with the
  // first frame.
  TemplateKernels(Backend& backend, std::vector<float> templates, const std::array<uint32_t, kCodebookWords>& codebook)
      : backend_(backend), template_table_(std::move(templates)), codebook_table_(codebook) {}
  // foreground: nonzero = foreground, the left view's size. mask_gradients: the gradients of the
  // foreground only (the subtraction-stereo scan), else of the whole view (the full scan).
  std::vector<TemplateScore> run(const GrayImage& left, const GrayImage& foreground,
                                 const std::vector<TemplateWindow>& windows, const TemplateScoreParams& params,
                                 bool mask_gradients, std::vector<KernelTime>* times);

 private:
  void reserve(const ImageShape& shape, size_t windows);
  Backend& backend_;
  std::vector<float> template_table_;
  std::array<uint32_t, kCodebookWords> codebook_table_;
  ImageShape shape_;
  size_t window_capacity_ = 0;
  std::unique_ptr<Buffer> image_, mask_, vertical_, horizontal_, gradient_integral_, mask_integral_, windows_,
      templates_, codebook_, scores_;
};

// The cascade on one window (seed 000 Fig. 1).
bool is_positive(const TemplateScore& s, const Model& m, Classifier c);
// The asc band the kernel computes the descriptors in, for the classifier.
std::pair<float, float> asc_band(const Model& m, Classifier c);

// A cluster of positive windows as a detection: 3D from the median disparity of the foreground
// inside its box (or, without any, the floor under its bottom centre), score = its windows.
std::optional<Detection> detection_of(const TemplateWindow& box, int windows, const SubtractionResult& stereo,
                                      const StereoRig& rig, const FloorPlane& floor, const WindowParams& params);

class Detector {
 public:
  using Options = DetectorOptions;
  // Throws Error "template model: ..." when the model is out of range.
  Detector(Backend& backend, Model model, DetectorOptions options = {});

  const Model& model() const { return model_; }
  int options_max_disparity() const { return options_.max_disparity; }
  // Block matching's candidates at the model's decimation.
  int max_disparity() const;
  // A cluster of more windows than this is a person (the classifier's minimum support - 1).
  double detection_threshold() const;
  // The person-free views; must come before detect. Sizes the stereo matcher to them.
  void learn(const StereoPair& background);
  bool learned() const { return stereo_ != nullptr; }
  FrameResult detect(const StereoPair& views, const StereoRig& rig, const FloorPlane& floor);

 private:
  Backend& backend_;
  Model model_;
  DetectorOptions options_;
  std::unique_ptr<SubtractionStereo> stereo_;
  TemplateKernels kernels_;
};

}  // namespace vkp::tmpl
