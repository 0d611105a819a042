// People in thermal images alone (a robot at night, a thermal camera without stereo): seed 002's
// filter bank on the backend, then warm blobs that are shaped and sized like people, with blobs of
// people side by side cut apart. Image boxes only; no 3D.
//
//   auto detector = vkp::ThermalPeopleDetector::create();            // the shipped model
//   vkp::ThermalDetections d = detector->detect(vkp::read_thermal_image("ir.jpg"));
//   for (const vkp::ThermalPerson& p : d.people) ...                 // p.box: pixels
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <vkpeople/backend.hpp>
#include <vkpeople/detections.hpp>
#include <vkpeople/detector.hpp>
#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

namespace vkp {

struct ThermalDetectorParams {
  std::shared_ptr<Backend> backend;       // default (null): create_backend(BackendKind::Auto)
  std::filesystem::path model_path;       // default: models_dir / "thermal.json"
  std::filesystem::path models_dir = VKPEOPLE_MODELS_DIR;
  bool keep_filtered = false;             // ThermalDetections::filtered gets the filter bank's image
};

struct ThermalPerson {
  ImageBox box;        // the warm silhouette's box, pixels
  double score = 0;    // its mean filtered value, 0..1
  bool split = false;  // cut from a blob of several people side by side
};

struct ThermalDetections {
  std::vector<ThermalPerson> people;
  std::vector<float> filtered;  // keep_filtered: the filter bank's image (0..255), one float per pixel
  std::vector<KernelTime> kernel_times;
};

class ThermalPeopleDetector {
 public:
  // Throws Error naming the parameter (the model file, its field) on bad input.
  static std::unique_ptr<ThermalPeopleDetector> create(const ThermalDetectorParams& params = {});
  virtual ~ThermalPeopleDetector() = default;
  // A radiometric image (ThermalImage::kelvin_per_unit > 0) uses the model's radiometric part, any
  // other its intensity part; Error when the model lacks it or the image is empty.
  virtual ThermalDetections detect(const ThermalImage& image) = 0;
  virtual std::string backend_description() const = 0;
};

}  // namespace vkp
