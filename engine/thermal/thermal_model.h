// The thermal person model: seed 002's filter bank (eq. 44) and the rules that turn its filtered
// image into people (thermal_people.h). A camera either measures temperature (radiometric: the
// bank in kelvin) or gives an automatically gained intensity (the bank in grey levels, 0..255);
// the model holds one part for each kind it was trained on. Trained by `vkpeople train thermal`
// (train/thermal/); a JSON file (docs/formats.md).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "engine/kernels/thermal_layout.h"

namespace vkp::thermal {

// How the filtered image becomes people.
struct BlobRules {
  double threshold = 128;    // filtered value (0..255) from which a pixel is warm like a person
  double grow = 64;          // a pixel at least this is warm too where it touches a warm pixel (<= threshold)
  int close_px = 2;          // half the height of the warm mask's closing (joins a body cut by a cold belt)
  double min_height = 0.05;  // a person is at least this fraction of the image's height tall
  double min_aspect = 1.2;   // height / width of one person
  double max_aspect = 6.0;
  double min_fill = 0.25;    // warm pixels / box area: limbs and a head leave the box part empty
  double max_fill = 1.0;     // a solid block (a car's warm bonnet) fills its box
  // A blob wider than max_width_ratio x its height holds several people side by side: it is cut
  // at the valleys of its column profile lower than split_valley x the lower of the two peaks.
  double max_width_ratio = 0.45;
  double split_valley = 0.6;
};

struct Part {
  std::vector<ThermalFilter> bank;  // in kelvin (radiometric) or grey levels (intensity)
  BlobRules rules;
};

// Seed 002's fusion thresholds (eqs. 64-66; engine/stereo_thermal/thermal_fusion.h), chosen on
// calibration sequences by `train thermal --fusion-calibration`.
struct Fusion {
  double eta1 = 0.3;  // covered / expected thermal area
  double eta2 = 0.3;  // warm / covered
};

struct Model {
  std::optional<Fusion> fusion;
  std::optional<Part> radiometric;
  std::optional<Part> intensity;
  std::string trained_on;  // what the trainer read, for the report
  // Throws Error "NAME: FIELD ..." for anything out of range.
  void validate(const std::string& name) const;
  // The part for an image: radiometric for a radiometric camera, else intensity. Throws Error
  // naming the model when it has no such part.
  const Part& part_for(bool radiometric_image, const std::string& name) const;
};

Model read_model(const std::string& path);
Model parse_model(const std::string& text, const std::string& name);
// Atomic; validates first.
void write_model(const std::string& path, const Model& m);

}  // namespace vkp::thermal
