// Seed 000's model (METHODS.md A): the pose templates' accumulated gradient features, the asc
// codebook, the cascade's thresholds and how windows are sized and scanned. Trained by
// `vkpeople train template` (train/template_asc/); a JSON file (docs/formats.md).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/kernels/template_layout.h"

namespace vkp::tmpl {

struct PoseTemplate {
  std::string pose;  // "front_back", "side", "walking"
  // The horizontal feature (kTemplateColumns column sums) then the vertical (kTemplateRows row
  // sums) of the averaged gradient image, each normalised to [0, 1].
  std::array<float, kTemplateFeatureLength> feature{};
  int samples = 0;   // training windows averaged
};

struct WindowParams {
  double person_height_m = 1.7;  // the window is the image of a person this tall and wide,
  double person_width_m = 0.7;   // standing upright on the floor (seed 000)
  int stride_px = 4;             // foreground pixels taken every stride_px columns and rows
  int min_height_px = 16;        // windows shorter than this are not scanned
  double max_range_m = 20;       // nor people standing farther than this from the camera
  // The views are scanned at 1/decimation of their resolution (seed 000 worked at 320x240);
  // boxes are reported in the views' own pixels. The trainer trains at the same.
  int decimation = 1;
};

struct AscParams {
  int upper_percent = 50;  // keypoints in the window's upper rows
  int step_px = 2;         // keypoint grid
  int edge = 24;           // minimum horizontal-edge magnitude of a keypoint
  int min_kinds = 8;       // human when more of the codebook's kinds are found than this - 1
};

struct Model {
  std::vector<PoseTemplate> templates;
  std::vector<uint16_t> codebook;  // distinct 9-bit asc codes
  double th1 = 0.3;                // R > th1: human (seed 000)
  double th2 = 0.0;                // th2 < R <= th1: asc decides; R <= th2: not human
  double template_only_th = 0.3;   // the threshold of the template-only classifier
  // A person needs this many positive windows, per classifier (the cascade, template alone, asc
  // alone).
  int min_support = 1;
  int template_only_support = 1;
  int asc_only_support = 1;
  // The subtraction-stereo scan correlates the gradients of the foreground only (true) or of the
  // whole view (false); the trainer keeps the one that calibrates better. The full scan always
  // takes the whole view's.
  bool mask_gradients = false;
  WindowParams windows;
  AscParams asc;
  // Throws Error "NAME: FIELD ..." for anything out of range.
  void validate(const std::string& name) const;
};

Model read_model(const std::string& path);
Model parse_model(const std::string& text, const std::string& name);
// Atomic; validates first.
void write_model(const std::string& path, const Model& m);

}  // namespace vkp::tmpl
