#include "train/rdsf/rdsf_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <span>

#include "engine/core/error.h"
#include "engine/kernels/integral_histogram.h"
#include "train/rdsf/detection_threshold.h"
#include "train/rdsf/pair_search.h"
#include "engine/rdsf/rdsf_detector.h"
#include "engine/rdsf/rdsf_rectangles.h"
#include "train/rdsf/rdsf_training_set.h"
#include "train/rdsf/stage_cascade.h"

namespace vkp::rdsf {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
constexpr float kRejected = -std::numeric_limits<float>::infinity();
constexpr int kMaxRounds = 100000;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void say(std::ostream* log, const std::string& line) {
  if (log) *log << "train: " << line << std::endl;
}

// The boosted samples and the calibration ones: every calibration_every-th dataset when there
// are that many (frames of one sequence are alike, so calibrating on frames of the boosted
// sequences is as optimistic as the training set), otherwise every calibration_every-th frame.
struct Sets {
  TrainingSet fit, calibration;
  bool by_dataset = false;
  Sets(int bins, bool by_dataset) : fit(bins), calibration(bins), by_dataset(by_dataset) {}
  bool calibrates(const LoadedFrame& f, const TrainOptions& o) const {
    const int unit = by_dataset ? f.dataset : f.frame / o.frame_step;
    return unit % o.calibration_every == o.calibration_every - 1;
  }
  TrainingSet& of(const LoadedFrame& f, const TrainOptions& o) { return calibrates(f, o) ? calibration : fit; }
};

Sets collect(Backend& backend, const Detector& det, const std::vector<SimDataset>& data, const TrainOptions& o) {
  Sets sets(det.model().binning.bins, static_cast<int>(data.size()) >= o.calibration_every);
  for_each_frame(backend, data, det.model(), o.samples, o.frame_step, [&](const LoadedFrame& f) {
    std::mt19937_64 rng = frame_rng(o.seed, f.dataset, f.frame);
    TrainingSet& set = sets.of(f, o);
    for (const Sample& s : frame_samples(det, f.depth, *f.camera, f.ground, f.people, o.samples, rng))
      set.add(f.view(), s.window, s.label, s.kind);
  });
  return sets;
}

Model to_model(const Model& base, const BoostResult& boost) {
  Model m = base;
  m.weak.clear();
  for (const WeakLut& w : boost.weak) {
    const auto [a, b] = pair_of(w.feature);
    m.weak.push_back({static_cast<uint16_t>(a), static_cast<uint16_t>(b), w.lut});
  }
  return m;
}

// Reject thresholds from the running sums of the calibration positives, each the lower of the
// plain and the occlusion-weighted sum, so the cascade holds whichever way the detector scores.
// All calibration positives, not only those above the threshold (direct backward pruning's
// choice): held-out sequences score lower than calibration ones, and thresholds set on the
// detected positives alone rejected 91% of held-out positives in trials.
void set_cascade(Model& m, const TrainingSet& set, const CascadeOptions& o) {
  const int weak = static_cast<int>(m.weak.size());
  std::vector<float> sums, plain(weak), weighted(weak);
  int positives = 0;
  for (int i = 0; i < set.size(); ++i) {
    if (set.labels()[i] < 0) continue;
    set.table().running_sums(m, i, false, plain);
    set.table().running_sums(m, i, true, weighted);
    for (int t = 0; t < weak; ++t) sums.push_back(std::min(plain[t], weighted[t]));
    ++positives;
  }
  require(positives > 0, "TrainOptions::data: the calibration datasets hold no positive window");
  const std::vector<float> r = rejection_thresholds(sums, positives, weak, o);
  for (int t = 0; t < weak; ++t) m.weak[t].reject_below = r[t];
}

// A training sample's score as the kernel computes it, soft cascade included (−inf if rejected).
float cascade_score(const Model& m, const FeatureTable& table, int i, bool occlusion) {
  std::vector<float> sums(m.weak.size());
  table.running_sums(m, i, occlusion, sums);
  for (size_t t = 0; t < sums.size(); ++t)
    if (sums[t] < m.weak[t].reject_below) return kRejected;
  return sums.back();
}

OperatingPoint training_point(const Model& m, const TrainingSet& set, double fp) {
  std::vector<float> pos, neg;
  for (int i = 0; i < set.size(); ++i) (set.labels()[i] > 0 ? pos : neg).push_back(cascade_score(m, set.table(), i, true));
  return at_false_positive_rate(pos, neg, fp);
}

SqrtHistograms sqrt_histograms(const FeatureTable& table) {
  SqrtHistograms q{table.bins(), table.samples(), {}};
  for (int r = 0; r < kRectangles; ++r) q.rectangles.push_back(table.sqrt_histograms(r));
  return q;
}

Model boost_model(Backend& backend, const Model& base, const Sets& sets, const TrainOptions& o, std::ostream* log,
                  json& phase) {
  const TrainingSet& set = sets.fit;
  const auto t0 = Clock::now();
  const BoostOptions& b = o.boost;
  StageChain chain(sets.calibration, o.cascade);
  json stages = json::array();
  AfterRound close_stages;
  if (o.cascade.stages)
    close_stages = [&](int round, const BoostResult& res, std::vector<double>& w) {
      if (!chain.ends_stage(round)) return;
      const Model partial = to_model(base, res);
      const float threshold = chain.close_stage(partial);
      const StageChain::Pruned pruned = chain.prune(partial, set, threshold, w);
      stages.push_back({{"weak_classifiers", round + 1}, {"threshold", threshold},
                        {"boosted_samples_removed", pruned.removed}, {"boosted_negatives_left", pruned.negatives_left},
                        {"calibration_positives_rejected", chain.positives_rejected()}});
      say(log, "stage after " + std::to_string(round + 1) + " weak classifiers: " + stages.back().dump());
    };
  PairSearch search(backend, sqrt_histograms(set.table()), set.labels(), all_rectangle_pairs(), b.lut_bins);
  const double coding_seconds = seconds_since(t0);
  say(log, "search: " + std::to_string(kPairs) + " pairs x " + std::to_string(set.size()) + " samples coded in " +
               std::to_string(coding_seconds) + " s");
  const BoostResult r = real_adaboost(PairFeatures(set.table()), search, set.labels(), b, [&](int round, const BoostResult& res) {
    if ((round + 1) % 25 == 0 || round + 1 == b.rounds)
      say(log, "round " + std::to_string(round + 1) + "/" + std::to_string(b.rounds) + ": Z " +
                   std::to_string(res.weak.back().z) + ", training error " + std::to_string(res.training_error.back()) +
                   " (" + std::to_string(static_cast<int>(seconds_since(t0))) + " s)");
  }, close_stages);
  Model m = to_model(base, r);
  if (o.cascade.stages) {
    std::vector<float> thresholds = chain.thresholds();
    thresholds.resize(m.weak.size(), -std::numeric_limits<float>::infinity());
    for (size_t t = 0; t < m.weak.size(); ++t) m.weak[t].reject_below = thresholds[t];
  } else {
    set_cascade(m, sets.calibration, o.cascade);
  }
  m.threshold = training_point(m, sets.calibration, o.target_fp).threshold;
  phase = {{"seconds", seconds_since(t0)}, {"coding_seconds", coding_seconds}, {"samples", set.size()}, {"calibration_threshold", m.threshold}, {"final_training_error", r.training_error.back()},
           {"first_z", r.weak.front().z}, {"last_z", r.weak.back().z}};
  if (o.cascade.stages) phase["stages"] = stages;
  return m;
}

// Hard negatives: full-frame scan windows the current model calls people, farther than the
// clearance from every person; a random few per frame, since neighbouring grid windows are alike.
json mine(Backend& backend, const Model& m, const std::vector<SimDataset>& data, const TrainOptions& o, int round,
          Sets& sets) {
  Detector det(backend, m);
  size_t windows = 0, evaluated = 0, false_pos = 0, added = 0, frames = 0;
  for_each_frame(backend, data, m, o.samples, o.frame_step, [&](const LoadedFrame& f) {
    const std::vector<Window> scan = det.scan(f.depth, *f.camera, f.ground);
    const std::vector<WindowScore> scores = det.score(f.depth, scan);
    std::vector<int> hard;
    for (size_t i = 0; i < scan.size(); ++i) {
      evaluated += scores[i].evaluated;
      if (!scores[i].rejected && scores[i].score > m.threshold &&
          floor_distance_to_people(scan[i].floor_point, f.people) >= o.samples.clearance_m)
        hard.push_back(static_cast<int>(i));
    }
    windows += scan.size();
    false_pos += hard.size();
    ++frames;
    std::mt19937_64 rng = frame_rng(o.seed + 7919 * (round + 1), f.dataset, f.frame);
    std::shuffle(hard.begin(), hard.end(), rng);
    for (int k = 0; k < o.mined_per_frame && k < static_cast<int>(hard.size()); ++k, ++added)
      sets.of(f, o).add(f.view(), scan[hard[k]], -1, SampleKind::kMined);
  });
  return {{"frames", frames}, {"windows", windows}, {"false_positive_windows", false_pos}, {"added", added},
          {"mean_weak_evaluated", windows ? static_cast<double>(evaluated) / windows : 0.0}};
}

// Held-out windows (sampled as for training, another stream) and full-frame scans, scored by
// the detector with and without occlusion weighting.
struct HeldOut {
  std::vector<float> pos[2], neg[2];  // [occlusion]
  std::vector<SampleKind> neg_kind;   // per negative
  std::vector<char> neg_clear;        // per negative: overlaps no person's window in the image
  size_t neg_evaluated = 0, pos_rejected = 0, scan_windows = 0, scan_evaluated = 0;
  // Rejected within the early stages (kEarlyStageEnd weak classifiers): held-out negatives, and
  // full-frame scan windows at least the clearance away from every person.
  size_t neg_early = 0, scan_clear = 0, scan_clear_early = 0;
};

bool stopped_early(const WindowScore& s) { return s.rejected && s.evaluated <= kEarlyStageEnd; }

// The image boxes of windows at every truth person (visible or not).
std::vector<ImageBox> person_boxes(const Detector& det, const LoadedFrame& f) {
  std::vector<ImageBox> out;
  for (const auto& t : f.people)
    if (auto w = det.window_at(f.depth, *f.camera, f.ground, t.floor_point)) out.push_back(w->box);
  return out;
}

// Whether b shares more than 20% of the smaller box with any of `boxes`: a negative that shows
// part of a person (a window in front of or behind them along the line of sight, or beside them).
bool overlaps_any(const ImageBox& b, const std::vector<ImageBox>& boxes) {
  for (const auto& q : boxes) {
    const double iw = std::min(b.u + b.w, q.u + q.w) - std::max(b.u, q.u);
    const double ih = std::min(b.v + b.h, q.v + q.h) - std::max(b.v, q.v);
    if (iw > 0 && ih > 0 && iw * ih > 0.2 * std::min(b.w * b.h, q.w * q.h)) return true;
  }
  return false;
}

// The first t weak classifiers of m, cascade off, for t = 8, 16, 32, ... and all of them: the
// models of the learning curve.
std::vector<Model> truncations(const Model& m) {
  std::vector<Model> out;
  for (size_t t = 8;; t *= 2) {
    const size_t n = std::min(t, m.weak.size());
    Model first = m;
    first.weak.resize(n);
    for (auto& w : first.weak) w.reject_below = -std::numeric_limits<float>::infinity();
    out.push_back(std::move(first));
    if (n == m.weak.size()) return out;
  }
}

// models[0] scored in full (windows and full-frame scans), the others on the same windows only;
// each held-out frame is loaded once for all of them.
std::vector<HeldOut> score_held_out(Backend& backend, const std::vector<Model>& models,
                                    const std::vector<SimDataset>& data, const TrainOptions& o) {
  DetectorOptions plain_options;
  plain_options.occlusion = false;
  std::vector<Detector> with, plain;
  for (const Model& m : models) {
    with.emplace_back(backend, m);
    plain.emplace_back(backend, m, plain_options);
  }
  std::vector<HeldOut> out(models.size());
  for_each_frame(backend, data, models[0], o.samples, 1, [&](const LoadedFrame& f) {
    std::mt19937_64 rng = frame_rng(o.seed ^ 0x5EEDull, 1000 + f.dataset, f.frame);
    std::vector<Window> windows;
    std::vector<int8_t> labels;
    const std::vector<ImageBox> people = person_boxes(with[0], f);
    std::vector<SampleKind> kinds;
    std::vector<char> clear;
    for (Sample& s : frame_samples(with[0], f.depth, *f.camera, f.ground, f.people, o.samples, rng)) {
      if (s.label < 0) {
        kinds.push_back(s.kind);
        clear.push_back(!overlaps_any(s.window.box, people));
      }
      windows.push_back(std::move(s.window));
      labels.push_back(s.label);
    }
    for (size_t k = 0; k < models.size(); ++k) {
      HeldOut& h = out[k];
      h.neg_kind.insert(h.neg_kind.end(), kinds.begin(), kinds.end());
      h.neg_clear.insert(h.neg_clear.end(), clear.begin(), clear.end());
      for (int occ = 0; occ < 2; ++occ) {
        const auto scores = (occ ? with[k] : plain[k]).score(f.depth, windows);
        for (size_t i = 0; i < windows.size(); ++i) {
          const float s = scores[i].rejected ? kRejected : scores[i].score;
          (labels[i] > 0 ? h.pos : h.neg)[occ].push_back(s);
          if (occ && labels[i] < 0) {
            h.neg_evaluated += scores[i].evaluated;
            h.neg_early += stopped_early(scores[i]);
          }
          if (occ && labels[i] > 0) h.pos_rejected += scores[i].rejected;
        }
      }
    }
    const auto scan = with[0].scan(f.depth, *f.camera, f.ground);
    const auto scan_scores = with[0].score(f.depth, scan);
    for (size_t i = 0; i < scan.size(); ++i) {
      out[0].scan_evaluated += scan_scores[i].evaluated;
      if (floor_distance_to_people(scan[i].floor_point, f.people) < o.samples.clearance_m) continue;
      ++out[0].scan_clear;
      out[0].scan_clear_early += stopped_early(scan_scores[i]);
    }
    out[0].scan_windows += scan.size();
  });
  return out;
}

// The held-out rates of the model's first t weak classifiers, cascade off: whether more rounds
// would still help, or the classifier stopped improving long before the last round.
json learning_curve(std::span<const Model> firsts, std::span<const HeldOut> scored, const TrainOptions& o) {
  json curve = json::array();
  for (size_t k = 0; k < firsts.size(); ++k) {
    const HeldOut& h = scored[k];
    std::vector<float> clear;
    for (size_t i = 0; i < h.neg_clear.size(); ++i)
      if (h.neg_clear[i]) clear.push_back(h.neg[1][i]);
    curve.push_back({{"weak_classifiers", firsts[k].weak.size()},
                     {"detection_rate_with_occlusion", at_false_positive_rate(h.pos[1], h.neg[1], o.target_fp).detection_rate},
                     {"detection_rate_without_occlusion", at_false_positive_rate(h.pos[0], h.neg[0], o.target_fp).detection_rate},
                     {"detection_rate_against_person_free_with_occlusion",
                      clear.empty() ? json(nullptr) : json(at_false_positive_rate(h.pos[1], clear, o.target_fp).detection_rate)}});
  }
  return curve;
}

json point_json(const OperatingPoint& p) {
  return {{"threshold", p.threshold}, {"detection_rate", p.detection_rate}, {"false_positive_rate", p.false_positive_rate}};
}

// Per negative kind: the share above the threshold, and the detection rate at the target rate
// against that kind alone (scan windows alone are closest to seed 001's random negatives).
json by_kind(const HeldOut& h, int occ, float threshold, double fp) {
  json j;
  for (SampleKind k : {SampleKind::kScan, SampleKind::kNearMiss, SampleKind::kObject}) {
    std::vector<float> neg;
    for (size_t i = 0; i < h.neg_kind.size(); ++i)
      if (h.neg_kind[i] == k) neg.push_back(h.neg[occ][i]);
    if (neg.empty()) continue;
    const auto above = std::count_if(neg.begin(), neg.end(), [&](float s) { return s > threshold; });
    j[kind_name(k)] = {{"negatives", neg.size()},
                       {"false_positive_rate_at_threshold", static_cast<double>(above) / neg.size()},
                       {"detection_rate_at_target_against_this_kind", at_false_positive_rate(h.pos[occ], neg, fp).detection_rate}};
  }
  return j;
}

// The detection rate at the target rate against negatives that show no person at all, the
// protocol closest to seed 001's (its negatives are windows without people).
json clear_point(const HeldOut& h, int occ, double fp) {
  std::vector<float> neg;
  for (size_t i = 0; i < h.neg_clear.size(); ++i)
    if (h.neg_clear[i]) neg.push_back(h.neg[occ][i]);
  if (neg.empty()) return nullptr;
  json j = point_json(at_false_positive_rate(h.pos[occ], neg, fp));
  j["negatives"] = neg.size();
  return j;
}

json evaluate(Backend& backend, Model& m, const std::vector<SimDataset>& held, const TrainOptions& o) {
  std::vector<Model> models = truncations(m);
  models.insert(models.begin(), m);
  const std::vector<HeldOut> scored = score_held_out(backend, models, held, o);
  const HeldOut& h = scored[0];
  require(!h.pos[1].empty() && !h.neg[1].empty(), "TrainOptions::held_out: the datasets gave no positive or no negative windows");
  const OperatingPoint with = at_false_positive_rate(h.pos[1], h.neg[1], o.target_fp);
  const OperatingPoint plain = at_false_positive_rate(h.pos[0], h.neg[0], o.target_fp);
  m.threshold = with.threshold;  // the detector scores with occlusion weighting by default
  return {{"against_person_free_negatives_with_occlusion", clear_point(h, 1, o.target_fp)},
          {"against_person_free_negatives_without_occlusion", clear_point(h, 0, o.target_fp)},
          {"by_negative_kind_with_occlusion", by_kind(h, 1, with.threshold, o.target_fp)},
          {"by_negative_kind_without_occlusion", by_kind(h, 0, plain.threshold, o.target_fp)},
          {"positives", h.pos[1].size()},
          {"negatives", h.neg[1].size()},
          {"target_false_positive_rate", o.target_fp},
          {"with_occlusion", point_json(with)},
          {"without_occlusion", point_json(plain)},
          {"positives_rejected_by_cascade", static_cast<double>(h.pos_rejected) / h.pos[1].size()},
          {"mean_weak_evaluated_negatives", static_cast<double>(h.neg_evaluated) / h.neg[1].size()},
          {"scan_windows", h.scan_windows},
          {"mean_weak_evaluated_scan", h.scan_windows ? static_cast<double>(h.scan_evaluated) / h.scan_windows : 0.0},
          {"negatives_rejected_within_8", static_cast<double>(h.neg_early) / h.neg[1].size()},
          {"scan_windows_clear_of_people", h.scan_clear},
          {"scan_clear_rejected_within_8", h.scan_clear ? static_cast<double>(h.scan_clear_early) / h.scan_clear : 0.0},
          {"learning_curve", learning_curve(std::span(models).subspan(1), std::span(scored).subspan(1), o)}};
}

// The detection threshold: the whole detector (scan, scores, merge) on every calibration frame,
// its detections matched to the people, and the F1-best threshold on their scores.
json calibrate_detections(Backend& backend, Model& m, const std::vector<SimDataset>& data, const TrainOptions& o,
                          const Sets& sets) {
  m.detection_threshold = 0.0f;
  Detector det(backend, m);
  MatchedScores scores;
  int frames = 0;
  for_each_frame(backend, data, m, o.samples, o.frame_step, [&](const LoadedFrame& f) {
    if (!sets.calibrates(f, o)) return;
    match_detections(det.detect(f.depth, *f.camera, f.ground).detections, f.ground, f.people, o.match_distance_m,
                     scores);
    ++frames;
  });
  const DetectionPoint p = best_f1_point(scores);
  m.detection_threshold = p.threshold;
  return {{"frames", frames}, {"people", scores.people}, {"true_positive_modes", scores.true_positive.size()},
          {"false_positive_modes", scores.false_positive.size()}, {"detection_threshold", p.threshold},
          {"precision", p.precision}, {"recall", p.recall}, {"f1", p.f1}};
}

json counts_json(const TrainingSet& s) {
  json j;
  for (SampleKind k : {SampleKind::kPositive, SampleKind::kScan, SampleKind::kNearMiss, SampleKind::kObject,
                       SampleKind::kMined})
    j[kind_name(k)] = s.count(k);
  j["total"] = s.size();
  j["table_mib"] = static_cast<double>(s.table().bytes()) / (1 << 20);
  return j;
}

json samples_json(const Sets& s) {
  return {{"boosted", counts_json(s.fit)},
          {"calibration", counts_json(s.calibration)},
          {"calibration_unit", s.by_dataset ? "dataset" : "frame"}};
}

// Every option before any dataset is read: a bad one must not cost a training run to find. The
// upper bounds are far above any useful run and keep an absurd one from running for days.
void check_options(const TrainOptions& o) {
  const auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };  // NaN fails
  require(!o.data.empty(), "TrainOptions::data: at least one dataset folder is required");
  require(in(o.boost.rounds, 1, kMaxRounds), "BoostOptions::rounds: must be in 1.." + std::to_string(kMaxRounds));
  require(in(o.boost.lut_bins, 2, 128), "BoostOptions::lut_bins: must be in 2..128");
  require(o.boost.shrinkage > 0 && o.boost.shrinkage <= 1, "BoostOptions::shrinkage: must be in (0, 1]");
  require(o.target_fp > 0 && o.target_fp < 1, "TrainOptions::target_fp: must be in (0, 1)");
  require(in(o.mining_rounds, 0, 100), "TrainOptions::mining_rounds: must be in 0..100");
  require(in(o.mined_per_frame, 1, 100000), "TrainOptions::mined_per_frame: must be in 1..100000");
  require(o.frame_step >= 1, "TrainOptions::frame_step: must be at least 1");
  require(o.calibration_every >= 2, "TrainOptions::calibration_every: must be at least 2");
  require(in(o.relative_bins, 0, DepthBinning::kMaxBins), "TrainOptions::relative_bins: must be in 0..64");
  require(in(o.histogram_step, 1, IntegralHistogramShape::kMaxStep), "TrainOptions::histogram_step: must be in 1..8");
  require(o.cascade.keep_positives > 0 && o.cascade.keep_positives <= 1, "CascadeOptions::keep_positives: must be in (0, 1]");
  require(std::isfinite(o.cascade.margin), "CascadeOptions::margin: must be a finite number");
  require(in(o.cascade.loss, 0, 0.5), "CascadeOptions::loss: must be in 0..0.5");
  require(in(o.cascade.stage_loss, 0, 0.5), "CascadeOptions::stage_loss: must be in 0..0.5");
  require(o.cascade.early_stage_loss < 0 || in(o.cascade.early_stage_loss, 0, 0.5),
          "CascadeOptions::early_stage_loss: must be in 0..0.5, or negative for stage_loss");
}

}  // namespace

TrainResult train_rdsf(Backend& backend, const TrainOptions& o, std::ostream* log) {
  check_options(o);
  const auto start = Clock::now();
  const auto data = open_datasets(o.data, "TrainOptions::data");
  const auto held = open_datasets(o.held_out, "TrainOptions::held_out");
  Model model;
  model.lut_bins = o.boost.lut_bins;
  model.relative_bins = o.relative_bins;
  model.histogram_step = o.histogram_step;
  json report = {{"seed", o.seed}, {"rounds", o.boost.rounds}, {"search", "exhaustive"},
                 {"search_backend", backend.device().name}, {"lut_bins", o.boost.lut_bins}, {"shrinkage", o.boost.shrinkage},
                 {"relative_bins", o.relative_bins}, {"histogram_step", o.histogram_step}, {"data", o.data}, {"held_out", o.held_out}, {"phases", json::array()}};

  auto t = Clock::now();
  Sets sets = collect(backend, Detector(backend, model), data, o);
  require(sets.calibration.size() > 0 && sets.fit.size() > 0,
          "TrainOptions::data: too few frames to keep every " + std::to_string(o.calibration_every) + "th for calibration");
  report["phases"].push_back({{"phase", "samples"}, {"seconds", seconds_since(t)}, {"samples", samples_json(sets)}});
  say(log, "samples: " + samples_json(sets).dump());

  json phase;
  model = boost_model(backend, model, sets, o, log, phase);
  phase["phase"] = "boost";
  report["phases"].push_back(phase);
  for (int r = 0; r < o.mining_rounds; ++r) {
    t = Clock::now();
    json mined = mine(backend, model, data, o, r, sets);
    mined["phase"] = "mining";
    mined["seconds"] = seconds_since(t);
    report["phases"].push_back(mined);
    say(log, "mining round " + std::to_string(r + 1) + ": " + mined.dump());
    model = boost_model(backend, model, sets, o, log, phase);
    phase["phase"] = "boost";
    report["phases"].push_back(phase);
  }
  report["samples"] = samples_json(sets);
  if (!held.empty()) {
    t = Clock::now();
    report["held_out_evaluation"] = evaluate(backend, model, held, o);
    report["phases"].push_back({{"phase", "evaluation"}, {"seconds", seconds_since(t)}});
    say(log, "held-out: " + report["held_out_evaluation"].dump());
  }
  t = Clock::now();
  json frames = calibrate_detections(backend, model, data, o, sets);
  frames["phase"] = "detection threshold";
  frames["seconds"] = seconds_since(t);
  report["phases"].push_back(frames);
  say(log, "detection threshold: " + frames.dump());
  report["threshold"] = model.threshold;
  report["detection_threshold"] = model.detection_threshold;
  report["weak_classifiers"] = model.weak.size();
  report["total_seconds"] = seconds_since(start);
  return {std::move(model), std::move(report)};
}

}  // namespace vkp::rdsf
