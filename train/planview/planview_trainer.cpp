#include "train/planview/planview_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/core/error.h"
#include "train/planview/svm_training.h"
#include "train/sim_datasets.h"

namespace vkp::planview {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void say(std::ostream* log, const std::string& line) {
  if (log) *log << "train: " << line << std::endl;
}

// How well one segmentation serves the classifier: the share of the people (seen well enough)
// that get a blob of their own with a silhouette, and the masses of those blobs.
struct Segmentation {
  double threshold = 0;
  int people = 0, found = 0, candidates = 0, frames = 0;
  std::vector<double> person_masses;
  double recall() const { return people > 0 ? static_cast<double>(found) / people : 0.0; }
};

Segmentation try_segmentation(Backend& backend, const Model& model, const std::vector<SimDataset>& data,
                              const TrainOptions& o) {
  Segmentation s;
  s.threshold = model.blobs.threshold_m2;
  for_each_frame(backend, model, data, o.frame_step,
                 [&](int, int, const std::vector<Candidate>& cands, const std::vector<TruthPerson>& people) {
                   ++s.frames;
                   s.candidates += static_cast<int>(cands.size());
                   for (const TruthPerson& p : people) s.people += p.visible >= o.labels.min_visible ? 1 : 0;
                   const std::vector<int> label = label_candidates(cands, people, o.labels);
                   for (size_t c = 0; c < cands.size(); ++c)
                     if (label[c] > kNegative) {
                       ++s.found;
                       s.person_masses.push_back(cands[c].blob.mass_m2);
                     }
                 });
  return s;
}

// The highest threshold whose share of people with a blob of their own is within one point of the
// best threshold's: a lower threshold that finds a few more people cuts many more blobs out of
// the noise and clutter of the floor plan, each a chance for a false alarm. And the least mass a
// blob needs: 0.8 x the 1st percentile of the people's blob masses at that threshold.
Model choose_segmentation(Backend& backend, Model model, const std::vector<SimDataset>& data, const TrainOptions& o,
                          json& report, std::ostream* log) {
  require(!o.thresholds.empty(), "train planview: no segmentation thresholds to try");
  model.blobs.min_mass_m2 = 0;
  std::vector<Segmentation> all;
  json tried = json::array();
  for (double t : o.thresholds) {
    model.blobs.threshold_m2 = t;
    Segmentation s = try_segmentation(backend, model, data, o);
    say(log, "segmentation threshold " + std::to_string(t) + " m^2: " + std::to_string(s.found) + " of " +
                 std::to_string(s.people) + " people have a blob, " + std::to_string(s.candidates) + " blobs in " +
                 std::to_string(s.frames) + " frames");
    tried.push_back({{"threshold_m2", t}, {"people", s.people}, {"people_with_a_blob", s.found},
                     {"blobs_per_frame", s.frames > 0 ? static_cast<double>(s.candidates) / s.frames : 0.0}});
    all.push_back(std::move(s));
  }
  double best_recall = 0;
  for (const Segmentation& s : all) best_recall = std::max(best_recall, s.recall());
  Segmentation best;
  for (Segmentation& s : all)
    if (s.recall() >= best_recall - 0.01 && s.threshold >= best.threshold) best = std::move(s);
  require(!best.person_masses.empty(), "train planview: no person got a blob of their own at any threshold");
  std::sort(best.person_masses.begin(), best.person_masses.end());
  const size_t p1 = best.person_masses.size() / 100;
  model.blobs.threshold_m2 = best.threshold;
  model.blobs.min_mass_m2 = 0.8 * best.person_masses[p1];
  report = {{"tried", tried}, {"threshold_m2", best.threshold}, {"min_mass_m2", model.blobs.min_mass_m2},
            {"people_with_a_blob", best.recall()}};
  return model;
}

std::vector<Sample> collect(Backend& backend, const Model& model, const std::vector<SimDataset>& data,
                            const TrainOptions& o, int* left_out) {
  std::vector<Sample> out;
  for_each_frame(backend, model, data, o.frame_step,
                 [&](int d, int f, const std::vector<Candidate>& cands, const std::vector<TruthPerson>& people) {
                   const std::vector<int> label = label_candidates(cands, people, o.labels);
                   for (size_t c = 0; c < cands.size(); ++c) {
                     if (label[c] < 0) {
                       if (left_out) ++*left_out;
                       continue;
                     }
                     out.push_back({cands[c].features, label[c], d, f});
                   }
                 });
  return out;
}

json counts_of(const std::vector<Sample>& samples) {
  int n[3] = {0, 0, 0};
  for (const Sample& s : samples) ++n[s.label];
  return {{"negative", n[kNegative]}, {"frontal", n[kFrontal]}, {"profile", n[kProfile]}};
}

json confusion_json(const Confusion& c) {
  json rows = json::object();
  for (int t = 0; t < 3; ++t) {
    json row = json::object();
    int total = 0;
    for (int p = 0; p < 3; ++p) {
      row[class_name(p)] = c[static_cast<size_t>(t)][static_cast<size_t>(p)];
      total += c[static_cast<size_t>(t)][static_cast<size_t>(p)];
    }
    row["accuracy"] = total > 0 ? static_cast<double>(c[static_cast<size_t>(t)][static_cast<size_t>(t)]) / total : 0.0;
    rows[class_name(t)] = row;
  }
  return rows;
}

}  // namespace

TrainResult train_planview(Backend& backend, const TrainOptions& o, std::ostream* log) {
  require(!o.data.empty(), "TrainOptions::data: no training datasets");
  require(o.folds >= 2 && o.folds <= 20, "TrainOptions::folds: must be 2..20, got " + std::to_string(o.folds));
  const Clock::time_point start = Clock::now();
  const std::vector<SimDataset> data = open_datasets(o.data, "TrainOptions::data");
  const std::vector<SimDataset> held_out = open_datasets(o.held_out, "TrainOptions::held_out");
  TrainResult r;
  json& rep = r.report;
  rep["seed"] = o.seed;
  rep["data"] = o.data;
  rep["held_out"] = o.held_out;

  Clock::time_point t = Clock::now();
  json segmentation;
  r.model = choose_segmentation(backend, Model{}, data, o, segmentation, log);
  segmentation["seconds"] = seconds_since(t);
  rep["segmentation"] = segmentation;

  t = Clock::now();
  int left_out = 0;
  const std::vector<Sample> samples = collect(backend, r.model, data, o, &left_out);
  say(log, std::to_string(samples.size()) + " samples (" + counts_of(samples).dump() + "), " + std::to_string(left_out) +
               " blobs left out");
  rep["samples"] = {{"counts", counts_of(samples)}, {"left_out", left_out}, {"seconds", seconds_since(t)}};

  t = Clock::now();
  const SvmTraining svm = train_svm(samples, o.folds, o.seed, r.model);
  say(log, "SVM: C " + std::to_string(svm.c) + ", gamma " + std::to_string(svm.gamma) + ", " +
               std::to_string(svm.support_vectors) + " support vectors");
  rep["svm"] = {{"c", svm.c},
                {"gamma", svm.gamma},
                {"folds", svm.folds},
                {"support_vectors", svm.support_vectors},
                {"export_disagreements", svm.export_disagreements},
                {"training_confusion", confusion_json(svm.training)},
                {"seconds", seconds_since(t)}};

  if (!held_out.empty()) {
    t = Clock::now();
    int held_left_out = 0;
    const std::vector<Sample> test = collect(backend, r.model, held_out, o, &held_left_out);
    const Confusion c = confusion_of(r.model, test);
    rep["held_out_evaluation"] = {{"counts", counts_of(test)},
                                  {"left_out", held_left_out},
                                  {"confusion", confusion_json(c)},
                                  {"seconds", seconds_since(t)}};
    say(log, "held-out confusion (rows truth, columns predicted): " + confusion_json(c).dump());
  }
  rep["total_seconds"] = seconds_since(start);
  return r;
}

}  // namespace vkp::planview
