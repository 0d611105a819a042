#include "eval/evaluation_frames.h"

#include <cmath>
#include <map>

#include "engine/core/error.h"

namespace vkp {

namespace {

std::map<int, const FrameDetections*> frames_by_number(const DetectionsFile& file, const std::string& name) {
  std::map<int, const FrameDetections*> by_number;
  for (const auto& f : file.frames)
    require(by_number.emplace(f.frame, &f).second, name + ": frame " + std::to_string(f.frame) + " appears twice");
  return by_number;
}

void check_plane(const std::optional<FloorPlane>& plane, const std::string& name) {
  if (!plane) return;
  const double n = plane->normal().norm();
  require(std::abs(n - 1.0) <= 1e-3, name + ": \"ground_plane\" normal (a, b, c) must have unit length, has " +
                                         std::to_string(n));
}

void check_options(const EvalOptions& o) {
  require(std::isfinite(o.rule.max_distance_m) && o.rule.max_distance_m >= 0,
          "match distance must be a finite number >= 0, got " + std::to_string(o.rule.max_distance_m));
  require(o.rule.min_iou > 0 && o.rule.min_iou <= 1, "minimum IoU must be in (0, 1]");
  require(std::isfinite(o.min_visible), "EvalOptions::min_visible: must be a finite number");
}

// Box IoU matching on files without boxes would score every person a miss without a word.
void check_boxes(const FrameDetections& f, const std::string& name) {
  for (size_t k = 0; k < f.detections.size(); ++k) {
    const ImageBox& b = f.detections[k].box;
    require(b.w > 0 && b.h > 0, name + ": frame " + std::to_string(f.frame) + ": detections[" + std::to_string(k) +
                                    "]: \"box\" needs a positive width and height for IoU matching");
  }
}

EvalFrame line_up(const FrameDetections& truth, const FrameDetections* pred, const EvalOptions& o,
                  const FloorPlane& floor) {
  EvalFrame f;
  f.frame = truth.frame;
  f.truths = truth.detections;
  if (pred != nullptr) f.preds = pred->detections;
  // A person without a single pixel read (hidden, or beyond what the sensor reads) cannot be found
  // from the frame: don't care whatever the minimum.
  for (const auto& t : f.truths)
    f.dont_care.push_back(t.visible.has_value() && (*t.visible < o.min_visible || *t.visible <= 0));
  f.cost = cost_matrix(o.rule, floor, f.truths, f.preds);
  return f;
}

}  // namespace

EvalFrames line_up_frames(const DetectionsFile& truth, const DetectionsFile& pred, const EvalOptions& options,
                          const EvalSources& sources) {
  check_options(options);
  check_plane(truth.ground_plane, sources.truth);
  check_plane(pred.ground_plane, sources.pred);
  const auto truth_frames = frames_by_number(truth, sources.truth);
  const auto pred_frames = frames_by_number(pred, sources.pred);
  for (const auto& [number, f] : pred_frames)
    require(truth_frames.count(number) != 0,
            sources.pred + ": frame " + std::to_string(number) + " is not in the truth " + sources.truth);

  EvalFrames out;
  out.floor_source = truth.ground_plane ? "truth" : pred.ground_plane ? "pred" : "default (level camera: x-z distance)";
  out.floor = truth.ground_plane.value_or(pred.ground_plane.value_or(FloorPlane{}));
  for (const auto& [number, t] : truth_frames) {
    const auto p = pred_frames.find(number);
    const FrameDetections* pf = p == pred_frames.end() ? nullptr : p->second;
    if (options.rule.kind != MatchRule::Kind::floor_distance) {
      check_boxes(*t, sources.truth);
      if (pf != nullptr) check_boxes(*pf, sources.pred);
    }
    out.frames.push_back(line_up(*t, pf, options, out.floor));
    const EvalFrame& f = out.frames.back();
    for (bool dc : f.dont_care) (dc ? out.dont_care : out.truths) += 1;
    out.preds += static_cast<int>(f.preds.size());
  }
  return out;
}

}  // namespace vkp
