// A depth detector of the engine (engine/planview/, engine/slices/) behind the PeopleDetector
// interface: its backend from DetectorParams, its floor tracked across frames (FrameFloor), its
// results as Detections. Engine is constructed from (Backend&, Model, Options) and has
// detect(const DepthFrame&, const FloorPlane&) returning {detections, candidates, kernel_times},
// and detection_threshold().
#pragma once
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <vkpeople/detector.hpp>

#include "engine/api/backend_choice.h"
#include "engine/api/frame_floor.h"
#include "engine/core/error.h"

namespace vkp {

// The engine's options from DetectorParams: min_score, checked.
template <class Options>
Options min_score_options(const DetectorParams& p) {
  Options o;
  if (p.min_score) {
    require(std::isfinite(*p.min_score), "DetectorParams::min_score: must be finite, got " + std::to_string(*p.min_score));
    o.min_score = *p.min_score;
  }
  return o;
}

template <class Engine>
class FloorDepthDetector final : public PeopleDetector {
 public:
  // load_model(p) reads the engine's model; it runs after the backend is made.
  template <class LoadModel>
  FloorDepthDetector(std::string name, const DetectorParams& p, LoadModel load_model)
      : name_(std::move(name)),
        backend_(backend_or_default(p.backend)),
        engine_(*backend_, load_model(p), min_score_options<typename Engine::Options>(p)),
        floor_(p.floor) {}

  std::string name() const override { return name_; }
  std::vector<Sensor> required_sensors() const override { return {Sensor::Depth}; }
  BackendInfo backend() const override { return describe(*backend_); }
  double detection_threshold() const override { return engine_.detection_threshold(); }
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
    auto r = engine_.detect(depth, floor->plane);
    out.people = std::move(r.detections);
    out.windows_scanned = r.candidates.size();
    out.kernel_times = std::move(r.kernel_times);
    return out;
  }

 private:
  std::string name_;
  std::shared_ptr<Backend> backend_;
  Engine engine_;
  FrameFloor floor_;
};

}  // namespace vkp
