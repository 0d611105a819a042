// vkpeople eval: detection and tracking scores of a prediction file against a truth file
// (docs/methods/evaluation.md defines them; docs/formats.md gives the --json output).
#include <cstdio>
#include <iostream>
#include <string>

#include <vkpeople/io.hpp>
#include "engine/core/error.h"
#include "eval/evaluation.h"
#include "eval/recorded_truth.h"
#include "engine/io/file_io.h"
#include "host/cli/commands.h"
#include "host/cli/eval_report.h"
#include "host/cli/pr_curve_plot.h"

namespace vkp::cli {

namespace {

struct EvalCommandOptions {
  std::string truth, pred, plot;
  double match_distance = 0.5;  // DESIGN.md's default
  bool iou = false;
  double min_visible = 0.0;
  bool json = false;
  bool distance_given = false;
};

std::string plot_subtitle(const Evaluation& e, const EvalCommandOptions& o) {
  char rule[64];
  if (o.iou) std::snprintf(rule, sizeof rule, "box IoU >= 0.5");
  else std::snprintf(rule, sizeof rule, "floor distance <= %.2f m", o.match_distance);
  return o.pred + ": " + std::to_string(e.truths) + " persons, " + std::to_string(e.preds) + " predictions, " + rule;
}

int run_eval(const EvalCommandOptions& o) {
  const std::string truth_text = read_file_bytes(o.truth);
  const bool recorded = is_recorded_truth(truth_text);
  const DetectionsFile truth = recorded ? parse_recorded_truth(truth_text, o.truth) : parse_detections(truth_text, o.truth);
  const DetectionsFile pred = read_detections(o.pred);
  EvalOptions options;
  options.rule.kind = o.iou ? MatchRule::Kind::box_iou : MatchRule::Kind::floor_distance;
  options.rule.max_distance_m = o.match_distance;
  options.min_visible = o.min_visible;
  if (recorded) {
    require(!o.iou && !o.distance_given, "--iou, --match-distance: the truth " + o.truth +
                                             " is of recorded frames, which fixes its own matching rule");
    options.rule = MatchRule::recorded();
  }
  const EvalSources sources{o.truth, o.pred};
  const Evaluation e = evaluate(truth, pred, options, sources);
  if (!o.plot.empty()) write_pr_curve_png(o.plot, e.pr_curve, e.ap, plot_subtitle(e, o));
  if (o.json) std::cout << eval_json(e, options).dump(2) << "\n";
  else std::cout << eval_summary(e, options, sources);
  return 0;
}

CommandRunner add_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvalCommandOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "detection and tracking scores of a detections file against the truth");
  cmd->add_option("--truth", o->truth,
                  "truth file (as `simulate` writes it: detections with id, visible; or the boxes of recorded "
                  "frames, as real_depth_dev/truth.json, which bring their own matching rule)")
      ->required();
  cmd->add_option("--pred", o->pred, "predictions (a detections file, as `detect` writes it)")->required();
  auto* distance = cmd->add_option("--match-distance", o->match_distance,
                                   "metres between the floor points of a truth and a prediction that still match "
                                   "(default 0.5); HOTA's similarity 1 - d / M falls to 0 there")
                       ->check(non_negative_number());
  cmd->add_flag("--iou", o->iou, "match image boxes at IoU >= 0.5 instead of floor distance")->excludes(distance);
  cmd->add_option("--min-visible", o->min_visible,
                  "truth persons with a smaller visible fraction are don't care (default 0: none)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("--plot", o->plot, "write the precision-recall curve to this .png")
      ->check(writable_png_file());
  return [o, distance] {
    o->distance_given = distance->count() > 0;
    return run_eval(*o);
  };
}

const CommandRegistration kRegistration("eval", add_eval_command);

}  // namespace
}  // namespace vkp::cli
