// People in one thermal image: the filter bank on the backend (one submission: the image up, the
// filtered image back), then the warm blobs on the host (thermal_blobs.h).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <vkpeople/detections.hpp>
#include <vkpeople/frames.hpp>

#include "engine/kernels/backend.h"
#include "engine/thermal/thermal_blobs.h"
#include "engine/thermal/thermal_model.h"

namespace vkp::thermal {

// The part's bank in the image's raw units: kelvin / kelvin_per_unit for a radiometric image,
// grey levels as they are otherwise.
std::vector<ThermalFilter> bank_in_units(const Part& part, const ThermalImage& image);

// A non-radiometric camera's picture of a frame: its automatic gain maps the frame's 1st..99.5th
// percentile linearly onto 0..255 (clipped, rounded), as such cameras' AGC does.
ThermalImage automatic_gain(const ThermalImage& image);

struct Filtered {
  ImageShape shape;
  std::vector<float> response;  // shape.pixels()
  std::vector<KernelTime> times;
};

// The filter bank's image of `image` on `backend`; its buffers are made per call (an image's size
// may change between calls).
Filtered filter_image(Backend& backend, const ThermalImage& image, const std::vector<ThermalFilter>& bank);

struct ImagePeople {
  std::vector<WarmBlob> people;
  Filtered filtered;
};

ImagePeople detect_people(Backend& backend, const Model& model, const std::string& model_name,
                          const ThermalImage& image);

}  // namespace vkp::thermal
