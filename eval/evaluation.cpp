#include "eval/evaluation.h"

#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace vkp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ratio(double num, double den) { return den > 0 ? num / den : kNaN; }

int distance_bin(const FloorPlane& floor, const Detection& d) {
  return static_cast<int>(std::floor(floor_distance_from_camera(floor, d.center)));  // 1 m bins
}

class BinCounter {
 public:
  explicit BinCounter(const FloorPlane& floor) : floor_(floor) {}

  void add(const EvalFrame& f, const FrameMatch& m) {
    for (auto [t, p] : m.matched) ++bin(f.truths[t]).tp;
    for (int t : m.missed) ++bin(f.truths[t]).fn;
    for (int p : m.false_detections) ++bin(f.preds[p]).fp;
  }

  std::vector<DistanceBin> bins() const {
    std::vector<DistanceBin> out;
    for (auto [index, b] : bins_) {
      b.min_m = index;
      b.truths = b.tp + b.fn;
      b.recall = ratio(b.tp, b.truths);
      b.precision = ratio(b.tp, b.tp + b.fp);
      out.push_back(b);
    }
    return out;
  }

 private:
  DistanceBin& bin(const Detection& d) { return bins_[distance_bin(floor_, d)]; }

  FloorPlane floor_;
  std::map<int, DistanceBin> bins_;
};

std::vector<int> all_columns(const EvalFrame& f) {
  std::vector<int> cols(f.preds.size());
  std::iota(cols.begin(), cols.end(), 0);
  return cols;
}

void set_rates(Evaluation& e) {
  e.precision = ratio(e.tp, e.tp + e.fp);
  e.recall = ratio(e.tp, e.truths);
  e.f1 = ratio(2.0 * e.tp, 2.0 * e.tp + e.fp + e.fn);  // = 2PR / (P + R)
  // seed 000 Sec. 5.2: "rate of the detected human out of every human", "rate of falsely
  // detected non-human against every human", "the rate that the detected human is truly a human"
  e.tp_rate = ratio(e.tp, e.truths);
  e.fd_rate = ratio(e.fp, e.truths);
  e.seed_precision = ratio(e.tp, e.tp + e.fp);
}

}  // namespace

Evaluation evaluate(const DetectionsFile& truth, const DetectionsFile& pred, const EvalOptions& options,
                    const EvalSources& sources) {
  const EvalFrames frames = line_up_frames(truth, pred, options, sources);
  Evaluation e;
  e.frames = static_cast<int>(frames.frames.size());
  e.truths = frames.truths;
  e.dont_care = frames.dont_care;
  e.preds = frames.preds;
  e.floor_source = frames.floor_source;
  BinCounter bins(frames.floor);
  for (const auto& f : frames.frames) {
    const FrameMatch m = match_frame(f.cost, f.dont_care, all_columns(f));
    e.tp += static_cast<int>(m.matched.size());
    e.fn += static_cast<int>(m.missed.size());
    e.fp += static_cast<int>(m.false_detections.size());
    e.ignored += static_cast<int>(m.ignored.size());
    bins.add(f, m);
  }
  set_rates(e);
  e.by_distance = bins.bins();
  e.pr_curve = precision_recall_curve(frames);
  e.ap = average_precision(e.pr_curve, e.truths);
  e.tracking = evaluate_tracking(frames, sources);
  e.hota = evaluate_hota(frames, options.rule, sources);
  return e;
}

}  // namespace vkp
