// ThermalPeopleDetector: the public face of engine/thermal/.
#include <vkpeople/thermal.hpp>

#include "engine/api/backend_choice.h"
#include "engine/core/error.h"
#include "engine/kernels/backend.h"
#include "engine/thermal/thermal_detector.h"

namespace vkp {

namespace {

class ModelThermalDetector final : public ThermalPeopleDetector {
 public:
  explicit ModelThermalDetector(const ThermalDetectorParams& p)
      : backend_(backend_or_default(p.backend)), keep_filtered_(p.keep_filtered) {
    require(!p.model_path.empty() || !p.models_dir.empty(),
            "ThermalDetectorParams::model_path: not set, and no ThermalDetectorParams::models_dir to find thermal.json in");
    model_name_ = (p.model_path.empty() ? p.models_dir / "thermal.json" : p.model_path).string();
    try {
      model_ = thermal::read_model(model_name_);
    } catch (const Error& e) {
      throw Error("ThermalDetectorParams::model_path: " + std::string(e.what()), e.code());
    }
  }

  ThermalDetections detect(const ThermalImage& image) override {
    thermal::ImagePeople found = thermal::detect_people(*backend_, model_, model_name_, image);
    ThermalDetections d;
    for (const thermal::WarmBlob& b : found.people) d.people.push_back({b.box, b.score, b.split});
    d.kernel_times = std::move(found.filtered.times);
    if (keep_filtered_) d.filtered = std::move(found.filtered.response);
    return d;
  }

  std::string backend_description() const override { return backend_->device().description; }

 private:
  std::shared_ptr<Backend> backend_;
  bool keep_filtered_;
  std::string model_name_;
  thermal::Model model_;
};

}  // namespace

std::unique_ptr<ThermalPeopleDetector> ThermalPeopleDetector::create(const ThermalDetectorParams& params) {
  return std::make_unique<ModelThermalDetector>(params);
}

}  // namespace vkp
