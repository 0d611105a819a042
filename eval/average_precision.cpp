#include "eval/average_precision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace vkp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct ScoredPred {
  double score;
  int frame;  // index into EvalFrames::frames
  int pred;
};

std::vector<ScoredPred> by_score(const EvalFrames& frames) {
  std::vector<ScoredPred> all;
  for (int f = 0; f < static_cast<int>(frames.frames.size()); ++f)
    for (int p = 0; p < static_cast<int>(frames.frames[f].preds.size()); ++p)
      all.push_back({frames.frames[f].preds[p].score, f, p});
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  return all;
}

// The running state of the sweep: the kept predictions of each frame and its counts. Lowering
// the threshold only changes the frames that gain a prediction, so only those are re-matched.
class Sweep {
 public:
  explicit Sweep(const EvalFrames& frames)
      : frames_(frames), kept_(frames.frames.size()), tp_(frames.frames.size(), 0), fp_(frames.frames.size(), 0) {}

  void keep(const ScoredPred& p) {
    kept_[p.frame].push_back(p.pred);
    // A prediction that can match no one is false whatever else is kept: no re-matching needed
    // (it keeps frames full of stray detections cheap).
    if ((frames_.frames[p.frame].cost.col(p.pred).array() == kInf).all()) {
      ++fp_[p.frame];
      ++total_fp_;
    } else {
      touched_.insert(p.frame);
    }
  }

  PrPoint rematch(double threshold) {
    for (int f : touched_) {
      total_tp_ -= tp_[f];
      total_fp_ -= fp_[f];
      const EvalFrame& frame = frames_.frames[f];
      const FrameMatch m = match_frame(frame.cost, frame.dont_care, kept_[f]);
      tp_[f] = static_cast<int>(m.matched.size());
      fp_[f] = static_cast<int>(m.false_detections.size());
      total_tp_ += tp_[f];
      total_fp_ += fp_[f];
    }
    touched_.clear();
    const double recall = frames_.truths > 0 ? static_cast<double>(total_tp_) / frames_.truths : kNaN;
    const int kept = total_tp_ + total_fp_;
    return {threshold, recall, kept > 0 ? static_cast<double>(total_tp_) / kept : kNaN, total_tp_, total_fp_};
  }

 private:
  const EvalFrames& frames_;
  std::vector<std::vector<int>> kept_;
  std::vector<int> tp_, fp_;
  std::set<int> touched_;
  int total_tp_ = 0, total_fp_ = 0;
};

}  // namespace

std::vector<PrPoint> precision_recall_curve(const EvalFrames& frames) {
  const std::vector<ScoredPred> preds = by_score(frames);
  Sweep sweep(frames);
  std::vector<PrPoint> curve;
  for (size_t i = 0; i < preds.size();) {
    const double threshold = preds[i].score;
    for (; i < preds.size() && preds[i].score == threshold; ++i) sweep.keep(preds[i]);
    const PrPoint point = sweep.rematch(threshold);
    if (point.tp + point.fp > 0) curve.push_back(point);
  }
  return curve;
}

double average_precision(const std::vector<PrPoint>& curve, int truths) {
  if (truths == 0) return kNaN;
  // envelope[k] = max precision over points k.. (the precision reachable at recall >= R_k)
  std::vector<double> envelope(curve.size());
  double best = 0;
  for (size_t k = curve.size(); k-- > 0;) envelope[k] = best = std::max(best, curve[k].precision);
  double ap = 0, previous_recall = 0;
  for (size_t k = 0; k < curve.size(); ++k) {
    ap += (curve[k].recall - previous_recall) * envelope[k];
    previous_recall = curve[k].recall;
  }
  return ap;
}

}  // namespace vkp
