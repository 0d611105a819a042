#include "engine/api/stereo_segments_people_detector.h"

#include <cmath>

#include "engine/api/backend_choice.h"
#include "engine/core/error.h"
#include "engine/stereo_segments/stereo_pipeline.h"

namespace vkp {

namespace {

double threshold_of(const DetectorParams& p) {
  if (!p.min_score) return seg::VerificationOptions{}.threshold;
  require(std::isfinite(*p.min_score), "DetectorParams::min_score: must be finite, got " + std::to_string(*p.min_score));
  return *p.min_score;
}

class StereoSegmentsPeopleDetector final : public PeopleDetector {
 public:
  explicit StereoSegmentsPeopleDetector(const DetectorParams& p)
      : backend_(backend_or_default(p.backend)),
        pipeline_(*backend_, p.floor),
        threshold_(threshold_of(p)),
        verify_(p.stereo_segments.verify) {}

  std::string name() const override { return "stereo-segments"; }
  std::vector<Sensor> required_sensors() const override { return {Sensor::Stereo}; }
  BackendInfo backend() const override { return describe(*backend_); }
  double detection_threshold() const override { return threshold_; }
  void reset() override { pipeline_.reset(); }

 protected:
  Detections run_detect(const SensorFrame& frame) override {
    const seg::PipelineResult r = pipeline_.run(frame);
    Detections out;
    out.floor_origin = r.floor_origin;
    if (!r.floor) return out;
    out.floor = *r.floor;
    out.windows_scanned = r.frame.segments.size();
    out.kernel_times = r.frame.kernel_times;
    for (const seg::StereoSegment& s : r.frame.segments) {
      // The size conditions (eqs. 31-35) reject before the template; the threshold applies to N_k.
      if (verify_ && !s.verification.rejected_by.empty() && s.verification.rejected_by != "template") continue;
      if (verify_ && s.verification.score <= threshold_) continue;
      if (s.pixels == 0) continue;
      Detection d;
      d.center = s.center;
      d.height = s.height;
      d.box = s.box;
      d.score = s.verification.score;
      d.method = "stereo-segments";
      out.people.push_back(std::move(d));
    }
    return out;
  }

 private:
  std::shared_ptr<Backend> backend_;
  seg::StereoSegmentsPipeline pipeline_;
  double threshold_;
  bool verify_;
};

}  // namespace

std::unique_ptr<PeopleDetector> make_stereo_segments_detector(const DetectorParams& params) {
  return std::make_unique<StereoSegmentsPeopleDetector>(params);
}

}  // namespace vkp
