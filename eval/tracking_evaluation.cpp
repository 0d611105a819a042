#include "eval/tracking_evaluation.h"

#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "engine/core/assignment.h"
#include "engine/core/error.h"

namespace vkp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double ratio(double num, double den) { return den > 0 ? num / den : kNaN; }

// CLEAR MOT's per-frame procedure, frame after frame, plus the id-overlap counts for IDF1.
class ClearMot {
 public:
  explicit ClearMot(const FloorPlane& floor) : floor_(floor) {}

  void add_frame(const EvalFrame& f) {
    std::vector<int> cared, ignored_truths, hyps;
    for (int t = 0; t < static_cast<int>(f.truths.size()); ++t) (f.dont_care[t] ? ignored_truths : cared).push_back(t);
    for (int p = 0; p < static_cast<int>(f.preds.size()); ++p)
      if (f.preds[p].track_id) hyps.push_back(p);

    std::vector<std::pair<int, int>> matches = keep_previous(f, cared, hyps);
    const std::vector<int> free_truths = unused(cared, matches, true);
    const std::vector<int> free_hyps = unused(hyps, matches, false);
    for (auto [t, p] : match_subset(f.cost, free_truths, free_hyps)) {
      count_switch(*f.truths[t].id, *f.preds[p].track_id);
      matches.emplace_back(t, p);
    }
    record(f, matches);
    const std::vector<int> leftover = unused(hyps, matches, false);
    std::set<int> suppressed;  // unmatched hypotheses on a don't-care person: not counted
    for (auto [t, p] : match_subset(f.cost, ignored_truths, leftover)) suppressed.insert(p);
    s_.fp += static_cast<int>(leftover.size() - suppressed.size());
    s_.fn += static_cast<int>(cared.size() - matches.size());
    s_.gt += static_cast<int>(cared.size());
    s_.hypotheses += static_cast<int>(hyps.size() - suppressed.size());
    count_overlaps(f, cared, hyps, suppressed);
  }

  TrackingScores scores() const {
    TrackingScores s = s_;
    s.mota = ratio(s.gt - (s.fn + s.fp + s.id_switches), s.gt);
    s.motp = ratio(distance_sum_, s.matches);
    s.idtp = id_true_positives();
    s.idf1 = ratio(2.0 * s.idtp, s.gt + s.hypotheses);
    s.idp = ratio(s.idtp, s.hypotheses);
    s.idr = ratio(s.idtp, s.gt);
    return s;
  }

 private:
  // Step 1 of CLEAR MOT: a pair matched in the previous frame stays matched while both are
  // present and still within the rule, even if a closer hypothesis has appeared.
  std::vector<std::pair<int, int>> keep_previous(const EvalFrame& f, const std::vector<int>& cared,
                                                 const std::vector<int>& hyps) const {
    std::vector<std::pair<int, int>> kept;
    for (int t : cared) {
      const auto prev = previous_.find(*f.truths[t].id);
      if (prev == previous_.end()) continue;
      for (int p : hyps)
        if (*f.preds[p].track_id == prev->second && f.cost(t, p) != kInf) kept.emplace_back(t, p);
    }
    return kept;
  }

  static std::vector<int> unused(const std::vector<int>& all, const std::vector<std::pair<int, int>>& matches,
                                 bool truth_side) {
    std::set<int> used;
    for (auto [t, p] : matches) used.insert(truth_side ? t : p);
    std::vector<int> rest;
    for (int i : all)
      if (used.count(i) == 0) rest.push_back(i);
    return rest;
  }

  // A new match is a switch when the person's last matched track, in any earlier frame, differs.
  void count_switch(int truth_id, int track_id) {
    const auto last = last_match_.find(truth_id);
    if (last != last_match_.end() && last->second != track_id) ++s_.id_switches;
  }

  void record(const EvalFrame& f, const std::vector<std::pair<int, int>>& matches) {
    previous_.clear();
    for (auto [t, p] : matches) {
      previous_[*f.truths[t].id] = *f.preds[p].track_id;
      last_match_[*f.truths[t].id] = *f.preds[p].track_id;
      distance_sum_ += floor_distance(floor_, f.truths[t].center, f.preds[p].center);
    }
    s_.matches += static_cast<int>(matches.size());
  }

  // IDF1 counts, for each (id, track id), the frames in which the two could be matched: both
  // present and within the rule, whatever the frame's own matching chose.
  void count_overlaps(const EvalFrame& f, const std::vector<int>& cared, const std::vector<int>& hyps,
                      const std::set<int>& suppressed) {
    for (int t : cared)
      for (int p : hyps)
        if (suppressed.count(p) == 0 && f.cost(t, p) != kInf) ++overlap_[{*f.truths[t].id, *f.preds[p].track_id}];
  }

  // The one-to-one id-to-track mapping with the most overlapping frames (Hungarian algorithm).
  int id_true_positives() const {
    std::map<int, int> row, col;
    for (const auto& [ids, n] : overlap_) {
      row.emplace(ids.first, static_cast<int>(row.size()));
      col.emplace(ids.second, static_cast<int>(col.size()));
    }
    Eigen::MatrixXd counts = Eigen::MatrixXd::Zero(row.size(), col.size());
    for (const auto& [ids, n] : overlap_) counts(row.at(ids.first), col.at(ids.second)) = n;
    const std::vector<int> assigned = min_cost_assignment(-counts);
    int idtp = 0;
    for (int r = 0; r < static_cast<int>(assigned.size()); ++r)
      if (assigned[r] >= 0) idtp += static_cast<int>(counts(r, assigned[r]));
    return idtp;
  }

  FloorPlane floor_;
  TrackingScores s_;
  double distance_sum_ = 0;
  std::map<int, int> previous_;    // id -> track id matched in the previous frame
  std::map<int, int> last_match_;  // id -> track id it was last matched to
  std::map<std::pair<int, int>, int> overlap_;
};

}  // namespace

std::optional<std::string> tracking_skip_reason(const EvalFrames& frames, const EvalSources& s) {
  bool tracked = false;
  for (const auto& f : frames.frames)
    for (const auto& p : f.preds) tracked = tracked || p.track_id.has_value();
  if (!tracked) return "no prediction in " + s.pred + " has a track_id";
  for (const auto& f : frames.frames)
    for (size_t t = 0; t < f.truths.size(); ++t)
      if (!f.dont_care[t] && !f.truths[t].id)
        return s.truth + ": frame " + std::to_string(f.frame) + ": detections[" + std::to_string(t) +
               "] has no \"id\", which tracking scores need";
  return std::nullopt;
}

void check_unique_ids(const EvalFrame& f, const EvalSources& s) {
  std::set<int> ids, tracks;
  for (const auto& t : f.truths)
    require(!t.id || ids.insert(*t.id).second,
            s.truth + ": frame " + std::to_string(f.frame) + ": id " + std::to_string(*t.id) + " appears twice");
  for (const auto& p : f.preds)
    require(!p.track_id || tracks.insert(*p.track_id).second, s.pred + ": frame " + std::to_string(f.frame) +
                                                                  ": track_id " + std::to_string(*p.track_id) +
                                                                  " appears twice");
}

TrackingResult evaluate_tracking(const EvalFrames& frames, const EvalSources& sources) {
  TrackingResult r;
  if (auto why = tracking_skip_reason(frames, sources)) {
    r.skipped_because = *why;
    return r;
  }
  ClearMot mot(frames.floor);
  for (const auto& f : frames.frames) {
    check_unique_ids(f, sources);
    mot.add_frame(f);
  }
  r.scores = mot.scores();
  return r;
}

}  // namespace vkp
