#include "eval/hota.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "engine/core/error.h"
#include "engine/core/assignment.h"
#include "eval/tracking_evaluation.h"

namespace vkp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// TrackEval's tolerance on "similarity >= alpha" and on a positive denominator.
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kAlphaCount = 19;

using IdPair = std::pair<int, int>;  // (truth id, track id)

double ratio(double num, double den) { return den > 0 ? num / den : kNaN; }

// What the whole sequence says about each pair of ids before any frame is matched.
struct IdCounts {
  std::map<int, int> truth_frames, track_frames;  // frames each id is present in
  // Per pair, summed over frames: sim / (sim's row sum + column sum − sim), a soft count of
  // the frames in which the two could be matched.
  std::map<IdPair, double> potential_matches;
};

void count_frame(const HotaFrame& f, IdCounts& c) {
  require(f.similarity.rows() == static_cast<Eigen::Index>(f.truth_ids.size()) &&
              f.similarity.cols() == static_cast<Eigen::Index>(f.track_ids.size()),
          "HOTA: a frame's similarity must be truths x tracks");
  for (int id : f.truth_ids) ++c.truth_frames[id];
  for (int id : f.track_ids) ++c.track_frames[id];
  const Eigen::VectorXd row_sums = f.similarity.rowwise().sum();
  const Eigen::RowVectorXd col_sums = f.similarity.colwise().sum();
  for (Eigen::Index i = 0; i < f.similarity.rows(); ++i)
    for (Eigen::Index j = 0; j < f.similarity.cols(); ++j) {
      const double s = f.similarity(i, j);
      const double denominator = row_sums(i) + col_sums(j) - s;
      if (s > 0 && denominator > kEps) c.potential_matches[{f.truth_ids[i], f.track_ids[j]}] += s / denominator;
    }
}

// The global alignment score: the Jaccard index of two ids' frames, counting the potential
// matches as their intersection.
double global_alignment(const IdCounts& c, const IdPair& ids) {
  const auto p = c.potential_matches.find(ids);
  if (p == c.potential_matches.end()) return 0.0;
  return p->second / (c.truth_frames.at(ids.first) + c.track_frames.at(ids.second) - p->second);
}

// The frame's one matching, for every alpha: the complete assignment of greatest total
// global alignment x similarity. Pairs are (row, column) of f.similarity.
std::vector<std::pair<int, int>> match_frame_by_alignment(const HotaFrame& f, const IdCounts& c) {
  Eigen::MatrixXd cost(f.similarity.rows(), f.similarity.cols());
  for (Eigen::Index i = 0; i < cost.rows(); ++i)
    for (Eigen::Index j = 0; j < cost.cols(); ++j)
      cost(i, j) = -global_alignment(c, {f.truth_ids[i], f.track_ids[j]}) * f.similarity(i, j);
  const std::vector<int> col_of_row = min_cost_assignment(cost);
  std::vector<std::pair<int, int>> pairs;
  for (int r = 0; r < static_cast<int>(col_of_row.size()); ++r)
    if (col_of_row[r] >= 0) pairs.emplace_back(r, col_of_row[r]);
  return pairs;
}

// The counts at one alpha over the sequence.
struct AlphaCounts {
  int tp = 0, fn = 0, fp = 0;
  double similarity_sum = 0;
  std::map<IdPair, int> matches;  // frames in which the two ids are a true positive
};

void add_matches(const HotaFrame& f, const std::vector<std::pair<int, int>>& pairs, double alpha,
                 AlphaCounts& a) {
  int tp = 0;
  for (auto [i, j] : pairs) {
    const double s = f.similarity(i, j);
    if (s < alpha - kEps) continue;
    ++tp;
    a.similarity_sum += s;
    ++a.matches[{f.truth_ids[i], f.track_ids[j]}];
  }
  a.tp += tp;
  a.fn += static_cast<int>(f.truth_ids.size()) - tp;
  a.fp += static_cast<int>(f.track_ids.size()) - tp;
}

// AssA, AssRe, AssPr: over the true positives, the mean of the association Jaccard index,
// recall and precision of the ids of each. With TPA = frames the pair is matched, the truth's
// frames are TPA + FNA and the track's TPA + FPA.
void set_association(const AlphaCounts& a, const IdCounts& c, HotaAtAlpha& h) {
  double assa = 0, assre = 0, asspr = 0;
  for (const auto& [ids, tpa] : a.matches) {
    const double truth = c.truth_frames.at(ids.first), track = c.track_frames.at(ids.second);
    assa += tpa * (tpa / (truth + track - tpa));
    assre += tpa * (tpa / truth);
    asspr += tpa * (tpa / track);
  }
  const double tp = std::max(1, a.tp);  // TrackEval's 0 without a match
  h.assa = assa / tp;
  h.assre = assre / tp;
  h.asspr = asspr / tp;
}

HotaAtAlpha scores_at(double alpha, const AlphaCounts& a, const IdCounts& c) {
  HotaAtAlpha h;
  h.alpha = alpha;
  h.tp = a.tp;
  h.fn = a.fn;
  h.fp = a.fp;
  h.deta = ratio(a.tp, a.tp + a.fn + a.fp);
  h.detre = ratio(a.tp, a.tp + a.fn);
  h.detpr = ratio(a.tp, a.tp + a.fp);
  set_association(a, c, h);
  h.loca = a.tp > 0 ? a.similarity_sum / a.tp : 1.0;
  h.hota = std::sqrt(h.deta * h.assa);
  return h;
}

HotaScores means_over_alpha(std::vector<HotaAtAlpha> by_alpha) {
  const auto mean = [&](double HotaAtAlpha::*field) {
    double sum = 0;
    for (const auto& h : by_alpha) sum += h.*field;
    return sum / static_cast<double>(by_alpha.size());
  };
  HotaScores s;
  s.hota = mean(&HotaAtAlpha::hota);
  s.deta = mean(&HotaAtAlpha::deta);
  s.assa = mean(&HotaAtAlpha::assa);
  // TP falls as alpha rises: none at the first alpha is none at all, and LocA is then undefined.
  s.loca = by_alpha.front().tp > 0 ? mean(&HotaAtAlpha::loca) : kNaN;
  s.detre = mean(&HotaAtAlpha::detre);
  s.detpr = mean(&HotaAtAlpha::detpr);
  s.assre = mean(&HotaAtAlpha::assre);
  s.asspr = mean(&HotaAtAlpha::asspr);
  s.by_alpha = std::move(by_alpha);
  return s;
}

}  // namespace

std::vector<double> hota_alphas() {
  std::vector<double> alphas;
  for (int k = 0; k < kAlphaCount; ++k) alphas.push_back(0.05 + 0.05 * k);
  return alphas;
}

double floor_similarity(double d, double match_distance) {
  require(match_distance > 0, "HOTA: the match distance must be > 0");
  return std::max(0.0, 1.0 - d / match_distance);
}

HotaScores hota_scores(const std::vector<HotaFrame>& frames) {
  IdCounts ids;
  for (const auto& f : frames) count_frame(f, ids);
  const std::vector<double> alphas = hota_alphas();
  std::vector<AlphaCounts> counts(alphas.size());
  for (const auto& f : frames) {
    const auto pairs = match_frame_by_alignment(f, ids);
    for (size_t k = 0; k < alphas.size(); ++k) add_matches(f, pairs, alphas[k], counts[k]);
  }
  std::vector<HotaAtAlpha> by_alpha;
  for (size_t k = 0; k < alphas.size(); ++k) by_alpha.push_back(scores_at(alphas[k], counts[k], ids));
  return means_over_alpha(std::move(by_alpha));
}

namespace {

std::optional<std::string> similarity_missing(const MatchRule& rule) {
  if (rule.kind == MatchRule::Kind::recorded_box)
    return "the matching rule of recorded truth has no similarity score for HOTA";
  if (rule.kind == MatchRule::Kind::floor_distance && rule.max_distance_m <= 0)
    return "HOTA's similarity 1 - d / match distance needs a match distance > 0";
  return std::nullopt;
}

double pair_similarity(const MatchRule& rule, const FloorPlane& floor, const Detection& truth,
                       const Detection& pred) {
  if (rule.kind == MatchRule::Kind::box_iou) return box_iou(truth.box, pred.box);
  return floor_similarity(floor_distance(floor, truth.center, pred.center), rule.max_distance_m);
}

// The frame's counted truths and, of the predictions with a track id, those that the detection
// matching does not give to a don't-care person.
HotaFrame hota_frame(const EvalFrame& f, const MatchRule& rule, const FloorPlane& floor) {
  std::vector<int> tracked, truths, preds;
  for (int p = 0; p < static_cast<int>(f.preds.size()); ++p)
    if (f.preds[p].track_id) tracked.push_back(p);
  const FrameMatch m = match_frame(f.cost, f.dont_care, tracked);
  const std::set<int> ignored(m.ignored.begin(), m.ignored.end());
  for (int t = 0; t < static_cast<int>(f.truths.size()); ++t)
    if (!f.dont_care[t]) truths.push_back(t);
  std::copy_if(tracked.begin(), tracked.end(), std::back_inserter(preds), [&](int p) { return !ignored.count(p); });

  HotaFrame h;
  h.similarity.resize(static_cast<Eigen::Index>(truths.size()), static_cast<Eigen::Index>(preds.size()));
  for (int t : truths) h.truth_ids.push_back(*f.truths[t].id);
  for (int p : preds) h.track_ids.push_back(*f.preds[p].track_id);
  for (size_t i = 0; i < truths.size(); ++i)
    for (size_t j = 0; j < preds.size(); ++j)
      h.similarity(i, j) = pair_similarity(rule, floor, f.truths[truths[i]], f.preds[preds[j]]);
  return h;
}

}  // namespace

HotaResult evaluate_hota(const EvalFrames& frames, const MatchRule& rule, const EvalSources& sources) {
  HotaResult r;
  auto why = tracking_skip_reason(frames, sources);
  if (!why) why = similarity_missing(rule);
  if (why) {
    r.skipped_because = *why;
    return r;
  }
  std::vector<HotaFrame> hota_frames;
  for (const auto& f : frames.frames) {
    check_unique_ids(f, sources);
    hota_frames.push_back(hota_frame(f, rule, frames.floor));
  }
  r.scores = hota_scores(hota_frames);
  return r;
}

}  // namespace vkp
