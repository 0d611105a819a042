#include "host/cli/eval_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace vkp::cli {

namespace {

using nlohmann::json;

json number(double v) { return std::isnan(v) ? json(nullptr) : json(v); }

std::string fixed(double v, int decimals, double scale = 1.0) {
  if (std::isnan(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v * scale);
  return buf;
}

bool by_iou(const EvalOptions& o) { return o.rule.kind == MatchRule::Kind::box_iou; }
bool by_distance(const EvalOptions& o) { return o.rule.kind == MatchRule::Kind::floor_distance; }

const char* matching_name(const EvalOptions& o) {
  switch (o.rule.kind) {
    case MatchRule::Kind::box_iou: return "iou";
    case MatchRule::Kind::recorded_box: return "recorded_box";
    case MatchRule::Kind::floor_distance: break;
  }
  return "floor_distance";
}

json bins_json(const std::vector<DistanceBin>& bins) {
  json out = json::array();
  for (const auto& b : bins)
    out.push_back({{"min_m", b.min_m}, {"max_m", b.min_m + 1}, {"truths", b.truths}, {"tp", b.tp}, {"fn", b.fn},
                   {"fp", b.fp}, {"recall", number(b.recall)}, {"precision", number(b.precision)}});
  return out;
}

json tracking_json(const TrackingResult& t) {
  if (!t.scores) return nullptr;
  const TrackingScores& s = *t.scores;
  return {{"mota", number(s.mota)}, {"motp", number(s.motp)}, {"idf1", number(s.idf1)},
          {"id_switches", s.id_switches}, {"idp", number(s.idp)}, {"idr", number(s.idr)},
          {"gt", s.gt}, {"hypotheses", s.hypotheses}, {"matches", s.matches}, {"fp", s.fp},
          {"fn", s.fn}, {"idtp", s.idtp}};
}

json hota_scores_json(const auto& h) {
  return {{"hota", number(h.hota)},   {"deta", number(h.deta)},   {"assa", number(h.assa)},
          {"loca", number(h.loca)},   {"detre", number(h.detre)}, {"detpr", number(h.detpr)},
          {"assre", number(h.assre)}, {"asspr", number(h.asspr)}};
}

const char* hota_similarity_name(const EvalOptions& o) { return by_iou(o) ? "iou" : "floor_distance"; }

json hota_json(const HotaResult& r, const EvalOptions& o) {
  if (!r.scores) return nullptr;
  json j = hota_scores_json(*r.scores);
  j["similarity"] = hota_similarity_name(o);
  json by_alpha = json::array();
  for (const auto& a : r.scores->by_alpha) {
    json entry = hota_scores_json(a);
    entry.update({{"alpha", a.alpha}, {"tp", a.tp}, {"fn", a.fn}, {"fp", a.fp}});
    by_alpha.push_back(entry);
  }
  j["by_alpha"] = by_alpha;
  return j;
}

std::string hota_summary(const HotaResult& r, const EvalOptions& o) {
  if (!r.scores) return "tracking: HOTA not scored (" + r.skipped_because + ")\n";
  const HotaScores& h = *r.scores;
  const std::string similarity = by_iou(o) ? "box IoU" : "1 - d / " + fixed(o.rule.max_distance_m, 2) + " m";
  return "tracking: HOTA " + fixed(h.hota, 3) + "  DetA " + fixed(h.deta, 3) + "  AssA " + fixed(h.assa, 3) +
         "  LocA " + fixed(h.loca, 3) + "  (DetRe " + fixed(h.detre, 3) + ", DetPr " + fixed(h.detpr, 3) + ", AssRe " +
         fixed(h.assre, 3) + ", AssPr " + fixed(h.asspr, 3) + "; similarity " + similarity + ")\n";
}

// HOTA is skipped whenever the other tracking scores are, for the same reason: one line then.
std::string tracking_summary(const Evaluation& e, const EvalOptions& o) {
  const auto& t = e.tracking.scores;
  if (!t) return "tracking: not scored (" + e.tracking.skipped_because + ")\n";
  return "tracking: MOTA " + fixed(t->mota, 3) + "  MOTP " + fixed(t->motp, 3) + " m  IDF1 " + fixed(t->idf1, 3) +
         "  ID switches " + std::to_string(t->id_switches) + "\n" + hota_summary(e.hota, o);
}

}  // namespace

json eval_json(const Evaluation& e, const EvalOptions& o) {
  json j = {{"precision", number(e.precision)}, {"recall", number(e.recall)}, {"f1", number(e.f1)},
            {"ap", number(e.ap)}, {"tp", e.tp}, {"fp", e.fp}, {"fn", e.fn},
            {"tp_rate", number(e.tp_rate)}, {"fd_rate", number(e.fd_rate)},
            {"seed_precision", number(e.seed_precision)}, {"by_distance", bins_json(e.by_distance)},
            {"tracking", tracking_json(e.tracking)}, {"hota", hota_json(e.hota, o)}, {"frames", e.frames},
            {"match_distance", by_distance(o) ? json(o.rule.max_distance_m) : json(nullptr)},
            {"matching", matching_name(o)},
            {"min_iou", by_distance(o) ? json(nullptr) : json(o.rule.min_iou)},
            {"min_visible", o.min_visible}, {"truths", e.truths}, {"dont_care", e.dont_care},
            {"preds", e.preds}, {"ignored", e.ignored}, {"ground_plane_from", e.floor_source}};
  if (!e.tracking.scores) j["tracking_skipped"] = e.tracking.skipped_because;
  if (!e.hota.scores) j["hota_skipped"] = e.hota.skipped_because;
  return j;
}

std::string eval_summary(const Evaluation& e, const EvalOptions& o, const EvalSources& sources) {
  std::ostringstream s;
  s << sources.pred << " against " << sources.truth << ": " << e.frames << " frames, " << e.truths << " persons";
  if (e.dont_care > 0) s << " (+" << e.dont_care << " don't care)";
  s << ", " << e.preds << " predictions; matched by ";
  if (by_iou(o)) s << "box IoU >= " << fixed(o.rule.min_iou, 2) << "\n";
  else if (!by_distance(o))
    s << "box IoU >= " << fixed(o.rule.min_iou, 2) << ", or box centre column inside and depth within "
      << fixed(o.rule.max_depth_gap_m, 2) << " m (recorded truth; truncated persons don't care)\n";
  else s << "floor distance <= " << fixed(o.rule.max_distance_m, 2) << " m (floor plane: " << e.floor_source << ")\n";
  s << "precision " << fixed(e.precision, 3) << "  recall " << fixed(e.recall, 3) << "  F1 " << fixed(e.f1, 3)
    << "  AP " << fixed(e.ap, 3) << "  (TP " << e.tp << ", FP " << e.fp << ", FN " << e.fn;
  if (e.ignored > 0) s << ", " << e.ignored << " on don't-care persons";
  s << ")\n";
  s << "seed 000 Table 1: TP rate " << fixed(e.tp_rate, 1, 100) << " %  FD rate " << fixed(e.fd_rate, 1, 100)
    << " %  precision " << fixed(e.seed_precision, 1, 100) << " %\n";
  s << "by distance from the camera:\n";
  for (const auto& b : e.by_distance)
    s << "  " << b.min_m << "-" << b.min_m + 1 << " m: recall " << fixed(b.recall, 3) << "  precision "
      << fixed(b.precision, 3) << "  (" << b.truths << " persons, TP " << b.tp << ", FP " << b.fp << ", FN " << b.fn
      << ")\n";
  s << tracking_summary(e, o);
  return s.str();
}

}  // namespace vkp::cli
