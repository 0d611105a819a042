#include "train/slices/slices_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

#include <vkpeople/io.hpp>

#include "engine/core/error.h"
#include "engine/slices/slices_detector.h"
#include "train/sim_datasets.h"

namespace vkp::slices {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct TruthPerson {
  Eigen::Vector3d floor_point;
  double visible = 1;
};

std::vector<TruthPerson> truth_people(const FrameDetections& truth, const FloorPlane& floor) {
  std::vector<TruthPerson> out;
  for (const Detection& d : truth.detections) out.push_back({floor.project(d.center), d.visible.value_or(1.0)});
  return out;
}

// Each detection (best first) takes the nearest unmatched person within match_m; the rest are
// negatives when farther than negative_m from everyone, else left out.
std::vector<ScoredCandidate> label(const std::vector<Detection>& dets, const std::vector<TruthPerson>& people,
                                   const FloorPlane& floor, const TrainOptions& o) {
  std::vector<ScoredCandidate> out;
  std::vector<bool> taken(people.size(), false);
  // Each person's index among those seen well enough to be found, or -1.
  std::vector<int> findable(people.size(), -1);
  for (size_t i = 0, n = 0; i < people.size(); ++i)
    if (people[i].visible >= o.min_visible) findable[i] = static_cast<int>(n++);
  for (const Detection& d : dets) {
    const Eigen::Vector3d at = floor.project(d.center);
    int best = -1;
    double best_m = o.match_m, nearest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < people.size(); ++i) {
      const double m = (people[i].floor_point - at).norm();
      nearest = std::min(nearest, m);
      if (!taken[i] && m < best_m) best = static_cast<int>(i), best_m = m;
    }
    ScoredCandidate s;
    s.error = 1 - d.score;
    s.distance_m = d.center.z();
    if (best >= 0) {
      taken[static_cast<size_t>(best)] = true;
      s.person = findable[static_cast<size_t>(best)];
    } else {
      s.negative = nearest > o.negative_m;
    }
    if (s.person >= 0 || s.negative) out.push_back(s);
  }
  return out;
}

int people_to_find(const std::vector<TruthPerson>& people, double min_visible) {
  return static_cast<int>(std::count_if(people.begin(), people.end(),
                                        [&](const TruthPerson& p) { return p.visible >= min_visible; }));
}

// Every frame_step-th frame of the datasets through the detector: visit(detections, people, floor).
void for_each_frame(Backend& backend, const Model& model, double min_score, const std::vector<SimDataset>& datasets,
                    int frame_step,
                    const std::function<void(const std::vector<Detection>&, const std::vector<TruthPerson>&,
                                             const FloorPlane&)>& visit) {
  DetectorOptions options;
  options.min_score = min_score;
  Detector detector(backend, model, options);
  for (const SimDataset& ds : datasets) {
    require(ds.truth.ground_plane.has_value(), ds.dir + ": the dataset's truth has no ground_plane");
    const FloorPlane& floor = *ds.truth.ground_plane;
    for (size_t i = 0; i < ds.frames.size(); i += static_cast<size_t>(frame_step)) {
      const DepthFrame depth = read_depth_png(ds.frames[i].path("depth"), ds.camera.depth.intrinsics());
      const FrameResult r = detector.detect(depth, floor);
      visit(r.detections, truth_people(ds.truth.frames.at(i), floor), floor);
    }
  }
}

nlohmann::json counts_json(int tp, int fp, int fn) {
  const double precision = tp + fp > 0 ? static_cast<double>(tp) / (tp + fp) : 0.0;
  const double recall = tp + fn > 0 ? static_cast<double>(tp) / (tp + fn) : 0.0;
  return {{"tp", tp}, {"fp", fp}, {"fn", fn}, {"precision", precision}, {"recall", recall}};
}

}  // namespace

double best_error_threshold(const std::vector<FrameCandidates>& frames, nlohmann::json* stats) {
  // Per person, the least error among their candidates: found for every threshold above it.
  std::vector<double> person_errors, negative_errors;
  int people = 0;
  for (const FrameCandidates& f : frames) {
    people += f.people;
    std::vector<double> least(static_cast<size_t>(std::max(f.people, 0)), std::numeric_limits<double>::infinity());
    for (const ScoredCandidate& c : f.candidates) {
      if (c.negative) negative_errors.push_back(c.error);
      if (c.person >= 0 && c.person < f.people)
        least[static_cast<size_t>(c.person)] = std::min(least[static_cast<size_t>(c.person)], c.error);
    }
    for (double e : least)
      if (std::isfinite(e)) person_errors.push_back(e);
  }
  std::sort(person_errors.begin(), person_errors.end());
  std::sort(negative_errors.begin(), negative_errors.end());
  // Candidate thresholds: just above each person's error (the counts change only there).
  double best_t = 0, best_f1 = -1;
  int best_tp = 0, best_fp = 0;
  for (double e : person_errors) {
    const double t = std::nextafter(e, 2.0);
    const int tp = static_cast<int>(std::lower_bound(person_errors.begin(), person_errors.end(), t) - person_errors.begin());
    const int fp =
        static_cast<int>(std::lower_bound(negative_errors.begin(), negative_errors.end(), t) - negative_errors.begin());
    const double f1 = 2.0 * tp / (2.0 * tp + fp + (people - tp));
    if (f1 > best_f1) best_f1 = f1, best_t = t, best_tp = tp, best_fp = fp;
  }
  if (stats != nullptr) {
    *stats = counts_json(best_tp, best_fp, people - best_tp);
    (*stats)["f1"] = std::max(best_f1, 0.0);
    (*stats)["people"] = people;
    (*stats)["negative_candidates"] = negative_errors.size();
    (*stats)["person_candidates"] = person_errors.size();
  }
  return std::clamp(best_t, 0.0, 1.0);
}

nlohmann::json choose_max_distance(const std::vector<FrameCandidates>& frames, const std::vector<double>& limits,
                                   Model& model) {
  nlohmann::json out = nlohmann::json::array();
  double best_f1 = -1;
  for (double limit : limits) {
    std::vector<FrameCandidates> within = frames;
    for (FrameCandidates& f : within)
      std::erase_if(f.candidates, [&](const ScoredCandidate& c) { return c.distance_m > limit; });
    nlohmann::json at;
    const double threshold = best_error_threshold(within, &at);
    out.push_back({{"max_distance_m", limit}, {"max_error", threshold}, {"at_threshold", at}});
    if (at["f1"].get<double>() > best_f1) {
      best_f1 = at["f1"].get<double>();
      model.max_distance_m = limit;
      model.max_error = threshold;
    }
  }
  return out;
}

TrainResult train_slices(Backend& backend, const TrainOptions& o, std::ostream* log) {
  require(o.frame_step >= 1, "train slices: --frame-step must be at least 1");
  const Clock::time_point start = Clock::now();
  const std::vector<SimDataset> train = open_datasets(o.data, "--data");
  const std::vector<SimDataset> held = open_datasets(o.held_out, "--held-out");
  TrainResult r;
  r.model = o.start;
  r.model.validate("train slices: the starting model");

  // Every fitted candidate, whatever its error (min_score below any score), for each reading of
  // eq. 4, flood fill and start rule.
  require(!o.floods.empty() && !o.every_peak.empty() && !o.over_maxima.empty() && !o.max_distances.empty(),
          "train slices: no flood fill, start rule, reading of eq. 4 or distance limit to try");
  nlohmann::json searched = nlohmann::json::array();
  double best_f1 = -1;
  std::vector<FrameCandidates> best_frames;
  for (const bool maxima : o.over_maxima)
  for (const auto& [fixed, codes] : o.floods)
  for (const bool peaks : o.every_peak) {
    Model m = r.model;
    m.max_distance_m = *std::max_element(o.max_distances.begin(), o.max_distances.end());
    m.slices.over_maxima = maxima;
    m.regions.fixed_range = fixed;
    m.regions.flood_codes = codes;
    m.fit.every_peak = peaks;
    std::vector<FrameCandidates> frames;
    for_each_frame(backend, m, -2.0, train, o.frame_step,
                   [&](const std::vector<Detection>& dets, const std::vector<TruthPerson>& people, const FloorPlane& floor) {
                     frames.push_back({label(dets, people, floor, o), people_to_find(people, o.min_visible)});
                   });
    nlohmann::json at;
    m.max_error = best_error_threshold(frames, &at);
    searched.push_back({{"over_maxima", maxima}, {"fixed_range", fixed}, {"flood_codes", codes}, {"every_peak", peaks},
                        {"max_error", m.max_error}, {"at_threshold", at}});
    if (log != nullptr)
      *log << "train slices: eq. 4 over " << (maxima ? "maxima" : "bins") << ", flood " << (fixed ? "fixed" : "floating")
           << " " << codes << (peaks ? ", every peak" : "")
           << ": F1 " << at["f1"] << " at " << m.max_error << " over " << frames.size() << " frames\n";
    if (at["f1"].get<double>() > best_f1) {
      best_f1 = at["f1"].get<double>();
      r.model = m;
      r.report["training"] = {{"datasets", o.data}, {"frames", frames.size()}, {"frame_step", o.frame_step}};
      best_frames = std::move(frames);
    }
  }
  r.report["training"]["flood_search"] = searched;
  const nlohmann::json distances = choose_max_distance(best_frames, o.max_distances, r.model);
  r.report["training"]["distance_search"] = distances;
  for (const auto& d : distances)
    if (d["max_distance_m"].get<double>() == r.model.max_distance_m) r.report["training"]["at_threshold"] = d["at_threshold"];
  r.report["max_distance_m"] = r.model.max_distance_m;
  r.report["training"]["seconds"] = seconds_since(start);
  r.report["max_error"] = r.model.max_error;
  r.report["labels"] = {{"match_m", o.match_m}, {"negative_m", o.negative_m}, {"min_visible", o.min_visible}};

  if (!held.empty()) {
    const Clock::time_point t = Clock::now();
    int tp = 0, fp = 0, people_total = 0;
    // Held out, every detection counts: found (matched), or a false alarm (matched no one),
    // beside people hidden too much to count either way.
    TrainOptions strict = o;
    strict.negative_m = o.match_m;
    for_each_frame(backend, r.model, 1 - r.model.max_error, held, 1,
                   [&](const std::vector<Detection>& dets, const std::vector<TruthPerson>& people, const FloorPlane& floor) {
                     for (const ScoredCandidate& c : label(dets, people, floor, strict)) {
                       if (c.person >= 0) ++tp;
                       if (c.negative) ++fp;
                     }
                     people_total += people_to_find(people, o.min_visible);
                   });
    r.report["held_out_evaluation"] = counts_json(tp, fp, people_total - tp);
    r.report["held_out_evaluation"]["datasets"] = o.held_out;
    r.report["held_out_evaluation"]["seconds"] = seconds_since(t);
  }
  r.report["total_seconds"] = seconds_since(start);
  if (log != nullptr)
    *log << "train slices: max_error " << r.model.max_error << ", max_distance_m " << r.model.max_distance_m << "\n";
  return r;
}

}  // namespace vkp::slices
