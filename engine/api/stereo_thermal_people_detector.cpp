#include "engine/api/stereo_thermal_people_detector.h"

#include <cmath>

#include "engine/api/backend_choice.h"
#include "engine/api/model_file.h"
#include "engine/core/error.h"
#include "engine/stereo_segments/stereo_pipeline.h"
#include "engine/stereo_thermal/thermal_fusion.h"
#include "engine/thermal/thermal_detector.h"

namespace vkp {

namespace {

class StereoThermalPeopleDetector final : public PeopleDetector {
 public:
  explicit StereoThermalPeopleDetector(const DetectorParams& p)
      : backend_(backend_or_default(p.backend)),
        pipeline_(*backend_, p.floor),
        model_name_(model_file(p, "thermal").string()),
        model_(read_model_file(p, "thermal", [](const std::string& path) { return thermal::read_model(path); })),
        verify_(p.stereo_segments.verify) {
    require(model_.fusion.has_value(),
            "DetectorParams::model_path: " + model_name_ + " has no fusion thresholds (train thermal --fusion-calibration)");
    warmth_threshold_ = model_.fusion->eta2;
    if (p.min_score) {
      require(std::isfinite(*p.min_score), "DetectorParams::min_score: must be finite, got " + std::to_string(*p.min_score));
      warmth_threshold_ = *p.min_score;
    }
  }

  std::string name() const override { return "stereo-thermal"; }
  std::vector<Sensor> required_sensors() const override { return {Sensor::Stereo, Sensor::Thermal}; }
  BackendInfo backend() const override { return describe(*backend_); }
  // A segment's score is its warm share S_f / S_p, reported from eta2 (eq. 66) up.
  double detection_threshold() const override { return model_.fusion->eta2; }
  void reset() override { pipeline_.reset(); }

 protected:
  Detections run_detect(const SensorFrame& frame) override {
    require(frame.camera.thermal.has_value() && frame.camera.stereo.has_value(),
            frame.source + ": stereo-thermal needs the camera setup's stereo rig and thermal section");
    const ThermalImage& image = *frame.thermal;
    const thermal::Part& part = model_.part_for(image.radiometric(), model_name_);
    const PinholeCamera& cam = frame.camera.thermal->camera;
    require(image.shape.width == cam.width() && image.shape.height == cam.height(),
            frame.source + ": the thermal image is not the size the camera setup's thermal section gives");
    const seg::PipelineResult r = pipeline_.run(frame);
    Detections out;
    out.floor_origin = r.floor_origin;
    if (!r.floor) return out;
    out.floor = *r.floor;
    thermal::Filtered filtered = thermal::filter_image(*backend_, image, thermal::bank_in_units(part, image));
    out.kernel_times = r.frame.kernel_times;
    out.kernel_times.insert(out.kernel_times.end(), filtered.times.begin(), filtered.times.end());
    fusion::FusionParams fp;
    fp.eta1 = model_.fusion->eta1, fp.eta2 = warmth_threshold_, fp.warm = part.rules.threshold;
    for (const seg::StereoSegment& s : r.frame.segments) {
      if (s.pixels == 0 || (verify_ && !s.verification.accepted)) continue;
      ++out.windows_scanned;
      const fusion::FusionEvidence e =
          fusion::fuse_segment(fusion::segment_pixels(s, r.frame.disparity), *frame.camera.stereo, *frame.camera.thermal,
                               filtered.response, fp);
      if (!e.kept) continue;
      Detection d;
      d.center = s.center;
      d.height = s.height;
      d.box = s.box;
      d.score = e.warmth();
      d.method = "stereo-thermal";
      out.people.push_back(std::move(d));
    }
    return out;
  }

 private:
  std::shared_ptr<Backend> backend_;
  seg::StereoSegmentsPipeline pipeline_;
  std::string model_name_;
  thermal::Model model_;
  bool verify_;
  double warmth_threshold_ = 0;  // eta2, or DetectorParams::min_score
};

}  // namespace

std::unique_ptr<PeopleDetector> make_stereo_thermal_detector(const DetectorParams& params) {
  return std::make_unique<StereoThermalPeopleDetector>(params);
}

}  // namespace vkp
