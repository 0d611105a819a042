#include "train/thermal/fusion_calibration.h"

#include <cmath>

#include "engine/core/error.h"
#include "engine/stereo_segments/stereo_pipeline.h"
#include "engine/stereo_thermal/thermal_fusion.h"
#include "engine/thermal/thermal_detector.h"
#include "eval/evaluation.h"

namespace vkp::thermal {

namespace {

using nlohmann::json;

// A verified segment as a detection, with its fusion evidence.
struct Candidate {
  Detection detection;
  double coverage = 0, warmth = 0;
};

struct Sequence {
  std::string dir;
  DetectionsFile truth;
  std::vector<std::vector<Candidate>> frames;
  std::vector<int> frame_numbers;
};

Sequence candidates_of(Backend& backend, const SimDataset& d, const Part& part, int frame_step) {
  require(d.camera.thermal && d.camera.stereo, d.dir + ": --fusion-calibration needs datasets with stereo and thermal");
  seg::StereoSegmentsPipeline pipeline(backend, std::nullopt);
  Sequence s;
  s.dir = d.dir;
  s.truth = d.truth;
  fusion::FusionParams fp;
  fp.warm = part.rules.threshold;
  for (size_t i = 0; i < d.frames.size(); i += static_cast<size_t>(frame_step)) {
    const SensorFrame frame = read_dataset_stereo_frame(d, i);
    const seg::PipelineResult r = pipeline.run(frame);
    const Filtered filtered = filter_image(backend, *frame.thermal, bank_in_units(part, *frame.thermal));
    std::vector<Candidate> found;
    for (const seg::StereoSegment& seg : r.frame.segments) {
      if (seg.pixels == 0 || !seg.verification.accepted) continue;
      const fusion::FusionEvidence e = fusion::fuse_segment(fusion::segment_pixels(seg, r.frame.disparity),
                                                            *d.camera.stereo, *d.camera.thermal, filtered.response, fp);
      Detection det;
      det.center = seg.center, det.height = seg.height, det.box = seg.box, det.method = "stereo-thermal";
      found.push_back({det, e.coverage(), e.warmth()});
    }
    s.frames.push_back(std::move(found));
    s.frame_numbers.push_back(d.frames[i].index);
  }
  return s;
}

const FrameDetections& truth_frame(const Sequence& s, int frame) {
  for (const FrameDetections& f : s.truth.frames)
    if (f.frame == frame) return f;
  throw io_error(s.dir + ": truth.json has no frame " + std::to_string(frame));
}

struct Totals {
  int tp = 0, fp = 0, truths = 0;
  double precision() const { return tp + fp > 0 ? static_cast<double>(tp) / (tp + fp) : 1.0; }
  double recall() const { return truths > 0 ? static_cast<double>(tp) / truths : 0.0; }
};

Totals score(const std::vector<Sequence>& seqs, double eta1, double eta2) {
  EvalOptions o;
  o.min_visible = 0.5;
  Totals t;
  for (const Sequence& s : seqs) {
    DetectionsFile truth = s.truth, pred;
    truth.frames.clear();
    for (size_t k = 0; k < s.frames.size(); ++k) {
      truth.frames.push_back(truth_frame(s, s.frame_numbers[k]));
      FrameDetections f;
      f.frame = s.frame_numbers[k];
      for (const Candidate& c : s.frames[k])
        if (c.coverage >= eta1 && c.warmth >= eta2) f.detections.push_back(c.detection);
      pred.frames.push_back(f);
    }
    const Evaluation e = evaluate(truth, pred, o);
    t.tp += e.tp, t.fp += e.fp, t.truths += e.truths;
  }
  return t;
}

}  // namespace

Fusion choose_fusion(Backend& backend, const std::vector<SimDataset>& datasets, const Part& radiometric, int frame_step,
                     double max_recall_loss, json* report, std::ostream* log) {
  std::vector<Sequence> seqs;
  for (const SimDataset& d : datasets) seqs.push_back(candidates_of(backend, d, radiometric, frame_step));
  const Totals verified = score(seqs, 0, 0);
  Fusion best{0, 0};
  Totals best_score = verified;
  for (double eta1 : {0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6})
    for (double eta2 : {0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}) {
      const Totals t = score(seqs, eta1, eta2);
      if (t.recall() < verified.recall() - max_recall_loss) continue;
      if (t.precision() > best_score.precision() ||
          (t.precision() == best_score.precision() && t.recall() > best_score.recall()))
        best = {eta1, eta2}, best_score = t;
    }
  if (log != nullptr)
    *log << "train thermal: fusion eta1 " << best.eta1 << ", eta2 " << best.eta2 << ": precision "
         << best_score.precision() << " recall " << best_score.recall() << " (verified segments: "
         << verified.precision() << ", " << verified.recall() << ")\n";
  if (report != nullptr)
    *report = {{"eta1", best.eta1},
               {"eta2", best.eta2},
               {"datasets", datasets.size()},
               {"verified", {{"precision", verified.precision()}, {"recall", verified.recall()}, {"tp", verified.tp}, {"fp", verified.fp}, {"truths", verified.truths}}},
               {"fused", {{"precision", best_score.precision()}, {"recall", best_score.recall()}, {"tp", best_score.tp}, {"fp", best_score.fp}, {"truths", best_score.truths}}}};
  return best;
}

}  // namespace vkp::thermal
