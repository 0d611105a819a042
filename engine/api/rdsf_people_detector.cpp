#include "engine/api/rdsf_people_detector.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "engine/api/backend_choice.h"
#include "engine/api/frame_floor.h"
#include "engine/api/model_file.h"
#include "engine/core/error.h"
#include "engine/kernels/backend.h"
#include "engine/rdsf/rdsf_detector.h"

namespace vkp {

namespace {

rdsf::Model load_model(const DetectorParams& p) {
  return read_model_file(p, "rdsf", [](const std::string& path) { return rdsf::read_model(path); });
}

rdsf::DetectorOptions options_of(const RdsfParams& p, const std::optional<double>& min_score) {
  require(p.grid_step_m >= 0.02 && p.grid_step_m <= 0.5,
          "RdsfParams::grid_step_m: must be in 0.02..0.5 m, got " + std::to_string(p.grid_step_m));
  require(p.decimation >= 1 && p.decimation <= 4,
          "RdsfParams::decimation: must be 1..4, got " + std::to_string(p.decimation));
  require(p.histogram_step >= 0 && p.histogram_step <= IntegralHistogramShape::kMaxStep,
          "RdsfParams::histogram_step: must be 0 (the model's) or 1.." + std::to_string(IntegralHistogramShape::kMaxStep) + ", got " +
              std::to_string(p.histogram_step));
  require(p.max_occluded >= 0 && p.max_occluded <= 1,
          "RdsfParams::max_occluded: must be in 0..1, got " + std::to_string(p.max_occluded));
  rdsf::DetectorOptions o;
  o.grid_step_m = p.grid_step_m;
  o.max_occluded = p.max_occluded;
  o.occlusion = p.occlusion;
  o.histogram_step = p.histogram_step;
  if (min_score) {
    require(std::isfinite(*min_score) && *min_score >= 0,
            "DetectorParams::min_score: must be a finite score >= 0, got " + std::to_string(*min_score));
    o.min_score = static_cast<float>(*min_score);
  }
  return o;
}

// The frame at 1/d of its resolution: pixel (u, v) of the small frame is pixel (d·u, d·v) of
// the frame, so f and c scale by 1/d; the 3D results need no change.
DepthFrame decimated(const DepthFrame& depth, int d) {
  DepthFrame small;
  small.width = depth.width / d;
  small.height = depth.height / d;
  small.source = depth.source;
  small.depth_m.resize(static_cast<size_t>(small.width) * small.height);
  for (int v = 0; v < small.height; ++v)
    for (int u = 0; u < small.width; ++u) small.depth_m[static_cast<size_t>(v) * small.width + u] = depth.at(d * u, d * v);
  const Intrinsics& k = *depth.camera;
  small.camera = Intrinsics{k.fx / d, k.fy / d, k.cx / d, k.cy / d, small.width, small.height};
  return small;
}

std::vector<ScoredWindow> scored_windows(const rdsf::FrameResult& r) {
  std::vector<ScoredWindow> out(r.windows.size());
  for (size_t i = 0; i < r.windows.size(); ++i)
    out[i] = {r.windows[i].floor_point, r.votes[i], r.windows[i].box, r.scores[i].score,
              static_cast<int>(r.scores[i].evaluated), r.scores[i].rejected != 0};
  return out;
}

// One frame through the detector: the scan and the scoring submission at start, the scores
// fetched from the device, then the merge on the host. The frame is held until finish().
class RdsfJob final : public PendingDetections::Job {
 public:
  RdsfJob(rdsf::Detector& detector, std::shared_ptr<const SensorFrame> frame, Detections head, int decimation,
          bool keep_windows)
      : detector_(detector), frame_(std::move(frame)), out_(std::move(head)), decimation_(decimation),
        keep_windows_(keep_windows) {
    if (decimation_ > 1) small_ = decimated(*frame_->depth, decimation_);
  }

  void submit() {
    const DepthFrame& view = this->view();
    windows_ = detector_.scan(view, PinholeCamera(*view.camera), out_.floor);
    device_.emplace(detector_.submit_scores(view, windows_));
  }

  Detections finish() override {
    if (!device_) return std::move(out_);  // no floor: nothing was submitted
    const DepthFrame& view = this->view();
    rdsf::FrameResult r = detector_.merge(view, PinholeCamera(*view.camera), out_.floor, std::move(windows_),
                                          std::move(scores_));
    const double d = decimation_;
    const auto grow = [d](ImageBox& b) { b = {b.u * d, b.v * d, b.w * d, b.h * d}; };
    for (auto& p : r.detections) grow(p.box);
    for (auto& w : r.windows) grow(w.box);
    out_.people = std::move(r.detections);
    out_.windows_scanned = r.windows.size();
    if (keep_windows_) out_.windows = scored_windows(r);
    frame_.reset();
    return std::move(out_);
  }

 protected:
  void run_fetch() override {
    if (!device_) return;
    out_.kernel_times = device_->wait();
    scores_ = detector_.read_scores(windows_.size());
  }

 private:
  const DepthFrame& view() const { return small_ ? *small_ : *frame_->depth; }

  rdsf::Detector& detector_;
  std::shared_ptr<const SensorFrame> frame_;
  Detections out_;
  int decimation_;
  bool keep_windows_;
  std::optional<DepthFrame> small_;  // the decimated frame, when decimation_ > 1
  std::vector<rdsf::Window> windows_;
  std::vector<rdsf::WindowScore> scores_;
  std::optional<PendingFrame> device_;
};

class RdsfPeopleDetector final : public PeopleDetector {
 public:
  explicit RdsfPeopleDetector(const DetectorParams& p)
      : backend_(backend_or_default(p.backend)),
        detector_(*backend_, load_model(p), options_of(p.rdsf, p.min_score)),
        floor_(p.floor),
        keep_windows_(p.keep_windows),
        decimation_(p.rdsf.decimation) {}
  ~RdsfPeopleDetector() override { settle(); }

  std::string name() const override { return "rdsf"; }
  std::vector<Sensor> required_sensors() const override { return {Sensor::Depth}; }
  BackendInfo backend() const override { return describe(*backend_); }
  double detection_threshold() const override { return detector_.model().detection_threshold; }
  void reset() override { floor_.reset(); }

 protected:
  Detections run_detect(const SensorFrame& frame) override {
    // The job only reads the frame and is finished before this returns: no copy.
    const auto job = start(std::shared_ptr<const SensorFrame>(&frame, [](const SensorFrame*) {}));
    job->fetch();
    return job->finish();
  }

  std::shared_ptr<PendingDetections::Job> run_submit(SensorFrame frame) override {
    return start(std::make_shared<const SensorFrame>(std::move(frame)));
  }

 private:
  // The floor (host), then the scan and the scoring submission; the job does the rest.
  std::shared_ptr<RdsfJob> start(std::shared_ptr<const SensorFrame> frame) {
    const DepthFrame& depth = *frame->depth;
    require(depth.camera.has_value(), depth.source + ": the depth frame has no camera intrinsics (DepthFrame::camera)");
    Detections head;
    const std::optional<TrackedFloor> floor = floor_.update(*frame);
    head.floor_origin = floor ? floor->origin : FloorOrigin::Missing;
    if (floor) head.floor = floor->plane;
    auto job = std::make_shared<RdsfJob>(detector_, std::move(frame), std::move(head), decimation_, keep_windows_);
    if (floor) job->submit();
    return job;
  }

  std::shared_ptr<Backend> backend_;
  rdsf::Detector detector_;
  FrameFloor floor_;
  bool keep_windows_;
  int decimation_;
};

}  // namespace

std::unique_ptr<PeopleDetector> make_rdsf_detector(const DetectorParams& params) {
  return std::make_unique<RdsfPeopleDetector>(params);
}

}  // namespace vkp
