#include "engine/api/template_people_detector.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "engine/api/backend_choice.h"
#include "engine/api/model_file.h"
#include "engine/core/error.h"
#include "engine/floor/floor_plane_estimator.h"
#include "engine/stereo/block_matcher.h"
#include "engine/stereo/stereo_image.h"
#include "engine/template_asc/template_detector.h"

namespace vkp {

namespace {

tmpl::DetectorOptions options_of(const DetectorParams& p) {
  tmpl::DetectorOptions o;
  o.scan = p.template_asc.full_scan ? tmpl::Scan::Full : tmpl::Scan::Foreground;
  switch (p.template_asc.classifier) {
    case TemplateClassifier::Both: o.classifier = tmpl::Classifier::Both; break;
    case TemplateClassifier::TemplateOnly: o.classifier = tmpl::Classifier::TemplateOnly; break;
    case TemplateClassifier::AscOnly: o.classifier = tmpl::Classifier::AscOnly; break;
  }
  require(p.template_asc.max_disparity >= 4 && p.template_asc.max_disparity <= kMaxDisparities,
          "DetectorParams::template_asc.max_disparity: must be 4.." + std::to_string(kMaxDisparities) + ", got " +
              std::to_string(p.template_asc.max_disparity));
  o.max_disparity = p.template_asc.max_disparity;
  if (p.min_score) {
    require(std::isfinite(*p.min_score), "DetectorParams::min_score: must be finite, got " + std::to_string(*p.min_score));
    o.min_score = *p.min_score;
  }
  return o;
}

// The floor in the person-free views: their whole-frame disparity as depth, and RANSAC on it.
std::optional<FloorPlane> floor_of_background(Backend& backend, const StereoPair& views, const StereoRig& rig,
                                              int max_disparity) {
  BlockMatcher matcher(backend, default_block_match_params(views.left.shape, max_disparity), false);
  return floor_in_disparity(matcher.compute(views.left, views.right, nullptr), rig, "the person-free views");
}

class TemplatePeopleDetector final : public PeopleDetector {
 public:
  explicit TemplatePeopleDetector(const DetectorParams& p)
      : backend_(backend_or_default(p.backend)),
        engine_(*backend_,
                read_model_file(p, "template", [](const std::string& path) { return tmpl::read_model(path); }),
                options_of(p)),
        fixed_floor_(p.floor),
        keep_windows_(p.keep_windows) {
    require(p.template_asc.background.has_value(),
            "DetectorParams::template_asc.background: the template detector needs the person-free stereo views");
    background_ = *p.template_asc.background;
    require(background_.left.shape.pixels() > 0 && background_.left.shape == background_.right.shape,
            "DetectorParams::template_asc.background: two non-empty views of one size are needed");
    engine_.learn(background_);
  }

  std::string name() const override { return "template"; }
  std::vector<Sensor> required_sensors() const override { return {Sensor::Stereo}; }
  BackendInfo backend() const override { return describe(*backend_); }
  double detection_threshold() const override { return engine_.detection_threshold(); }
  void reset() override {
    engine_.learn(background_);
    floor_.reset();
  }

 protected:
  Detections run_detect(const SensorFrame& frame) override {
    require(frame.camera.stereo.has_value(), frame.source + ": the frame's camera setup has no stereo rig (baseline)");
    const StereoRig& rig = *frame.camera.stereo;
    const StereoPair& views = *frame.stereo;
    require(views.left.shape == background_.left.shape && views.right.shape == background_.left.shape,
            frame.source + ": the stereo views are not the size of the person-free views");
    require(rig.left.width() == views.left.shape.width && rig.left.height() == views.left.shape.height,
            frame.source + ": the stereo rig's camera is not the size of the views");
    Detections out;
    const std::optional<FloorPlane> floor = floor_for(frame, rig);
    if (!floor) {
      out.floor_origin = FloorOrigin::Missing;
      return out;
    }
    out.floor = *floor;
    out.floor_origin = origin_;
    tmpl::FrameResult r = engine_.detect(views, rig, *floor);
    out.people = std::move(r.detections);
    out.windows_scanned = r.windows.size();
    out.kernel_times = std::move(r.kernel_times);
    if (keep_windows_) {
      for (const tmpl::WindowResult& w : r.windows) {
        ScoredWindow s;
        s.floor_point = s.vote = w.window.floor_point;
        s.box = {static_cast<double>(w.window.box.x), static_cast<double>(w.window.box.y),
                 static_cast<double>(w.window.box.w), static_cast<double>(w.window.box.h)};
        s.score = w.score.best;
        s.evaluated = static_cast<int>(w.score.asc_kinds);
        s.rejected = !w.positive;
        out.windows.push_back(s);
      }
      cv::Mat mask = r.stereo.masks.left.foreground;
      if (mask.cols != views.left.shape.width || mask.rows != views.left.shape.height)
        cv::resize(mask, mask, cv::Size(views.left.shape.width, views.left.shape.height), 0, 0, cv::INTER_NEAREST);
      out.foreground = to_gray_image(mask);
    }
    return out;
  }

 private:
  std::optional<FloorPlane> floor_for(const SensorFrame& frame, const StereoRig& rig) {
    if (fixed_floor_) {
      origin_ = FloorOrigin::Given;
      return fixed_floor_;
    }
    if (frame.camera.camera_to_world) {
      origin_ = FloorOrigin::Mount;
      return floor_from_camera_to_world(*frame.camera.camera_to_world);
    }
    if (!floor_) floor_ = floor_of_background(*backend_, background_, rig, engine_.options_max_disparity());
    origin_ = FloorOrigin::Estimated;
    return floor_;
  }

  std::shared_ptr<Backend> backend_;
  tmpl::Detector engine_;
  std::optional<FloorPlane> fixed_floor_;
  std::optional<FloorPlane> floor_;  // found in the person-free views, once
  FloorOrigin origin_ = FloorOrigin::Estimated;
  bool keep_windows_ = false;
  StereoPair background_;
};

}  // namespace

std::unique_ptr<PeopleDetector> make_template_detector(const DetectorParams& params) {
  return std::make_unique<TemplatePeopleDetector>(params);
}

}  // namespace vkp
