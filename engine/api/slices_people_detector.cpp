#include "engine/api/slices_people_detector.h"

#include <cmath>
#include <optional>
#include <string>

#include "engine/api/backend_choice.h"
#include "engine/api/frame_floor.h"
#include "engine/api/model_file.h"
#include "engine/core/error.h"
#include "engine/slices/slices_detector.h"

namespace vkp {

namespace {

slices::Model load_model(const DetectorParams& p) {
  return read_model_file(p, "slices", [](const std::string& path) { return slices::read_model(path); });
}

slices::DetectorOptions options_of(const DetectorParams& p) {
  slices::DetectorOptions o;
  if (p.min_score) {
    require(std::isfinite(*p.min_score), "DetectorParams::min_score: must be finite, got " + std::to_string(*p.min_score));
    o.min_score = *p.min_score;
  }
  return o;
}

class SlicesPeopleDetector final : public PeopleDetector {
 public:
  explicit SlicesPeopleDetector(const DetectorParams& p)
      : backend_(backend_or_default(p.backend)), detector_(*backend_, load_model(p), options_of(p)), floor_(p.floor) {}

  std::string name() const override { return "slices"; }
  std::vector<Sensor> required_sensors() const override { return {Sensor::Depth}; }
  BackendInfo backend() const override { return describe(*backend_); }
  double detection_threshold() const override { return detector_.detection_threshold(); }
  void reset() override { floor_.reset(); }

 protected:
  Detections run_detect(const SensorFrame& frame) override {
    const DepthFrame& depth = *frame.depth;
    require(depth.camera.has_value(), depth.source + ": the depth frame has no camera intrinsics (DepthFrame::camera)");
    Detections out;
    const std::optional<TrackedFloor> floor = floor_.update(frame);
    out.floor_origin = floor ? floor->origin : FloorOrigin::Missing;
    if (!floor) return out;
    out.floor = floor->plane;
    slices::FrameResult r = detector_.detect(depth, floor->plane);
    out.people = std::move(r.detections);
    out.windows_scanned = r.candidates.size();
    out.kernel_times = std::move(r.kernel_times);
    return out;
  }

 private:
  std::shared_ptr<Backend> backend_;
  slices::Detector detector_;
  FrameFloor floor_;
};

}  // namespace

std::unique_ptr<PeopleDetector> make_slices_detector(const DetectorParams& params) {
  return std::make_unique<SlicesPeopleDetector>(params);
}

}  // namespace vkp
