// vkpeople train METHOD: trains a detector's model on simulated datasets and writes it with
// MODEL.report.json beside it. rdsf (docs/methods/rdsf_training.md) is here; planview
// (docs/methods/planview.md) in train_planview.cpp, slices (docs/methods/slices.md) in
// train_slices.cpp, template (docs/methods/template_asc.md) in train_template.cpp, thermal
// (docs/methods/stereo_thermal.md) in train_thermal.cpp.
#include <iostream>
#include <memory>

#include "engine/core/error.h"
#include "train/rdsf/rdsf_trainer.h"
#include "host/backend_factory.h"
#include "host/cli/commands.h"
#include "host/cli/train_outputs.h"
#include "host/cli/train_planview.h"
#include "host/cli/train_slices.h"
#include "host/cli/train_template.h"
#include "host/cli/train_thermal.h"

namespace vkp::cli {

namespace {

struct TrainCliOptions {
  rdsf::TrainOptions train;
  std::string out;
  BackendChoice backend{"cpu"};
};

void print_summary(const nlohmann::json& r) {
  std::cout << "samples: " << r["samples"].dump() << "\n";
  for (const auto& p : r["phases"]) std::cout << "phase " << p["phase"].get<std::string>() << ": " << p["seconds"] << " s\n";
  if (r.contains("held_out_evaluation")) {
    const auto& e = r["held_out_evaluation"];
    std::cout << "held-out detection rate at " << e["target_false_positive_rate"] << " false positives per window: "
              << e["with_occlusion"]["detection_rate"] << " with occlusion weighting, "
              << e["without_occlusion"]["detection_rate"] << " without\n"
              << "mean weak classifiers evaluated: " << e["mean_weak_evaluated_negatives"] << " on held-out negatives, "
              << e["mean_weak_evaluated_scan"] << " on full-frame scans\n";
  }
  std::cout << "threshold " << r["threshold"] << ", " << r["weak_classifiers"] << " weak classifiers, "
            << r["total_seconds"] << " s in all\n";
}

int run_train(const TrainCliOptions& o) {
  require(!o.out.empty(), "--out: required (the model file to write)");
  const auto backend = make_backend(o.backend);
  const rdsf::TrainResult r = rdsf::train_rdsf(*backend, o.train, &std::cerr);
  write_model_and_report(o.out, [&](const std::string& path) { rdsf::write_model(path, r.model); }, r.report);
  print_summary(r.report);
  return 0;
}

CommandRunner add_train_rdsf(CLI::App& train) {
  auto o = std::make_shared<TrainCliOptions>();
  CLI::App* cmd = train.add_subcommand("rdsf", "Real AdaBoost RDSF classifier with a soft cascade and mining");
  auto& t = o->train;
  cmd->add_option("--data", t.data, "training dataset folders (vkpeople simulate --out)")->required()->expected(1, -1);
  cmd->add_option("--out", o->out, "model file to write (JSON); the report goes to MODEL.report.json")
      ->required()
      ->check(writable_output_file());
  cmd->add_option("--held-out", t.held_out, "evaluation dataset folders (other seeds)")->expected(1, -1);
  cmd->add_option("--rounds", t.boost.rounds, "boosting rounds = weak classifiers")->capture_default_str();
  cmd->add_option("--shrinkage", t.boost.shrinkage, "each weak classifier's table scaled by this (1: plain Real AdaBoost)")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  cmd->add_option("--seed", t.seed, "seed of sampling")->capture_default_str();
  cmd->add_option("--mining-rounds", t.mining_rounds, "hard-negative mining rounds")->capture_default_str();
  cmd->add_option("--mined-per-frame", t.mined_per_frame, "false positives kept per frame per mining round")
      ->capture_default_str();
  cmd->add_option("--frame-step", t.frame_step, "use every n-th training frame")->capture_default_str();
  cmd->add_option("--cascade-keep", t.cascade.keep_positives,
                  "fraction of detected calibration positives every cascade stage keeps")->capture_default_str();
  cmd->add_option("--cascade-margin", t.cascade.margin, "subtracted from every rejection threshold")
      ->capture_default_str();
  cmd->add_option("--cascade-loss", t.cascade.loss, "share of the kept positives the cascade may reject")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  cmd->add_flag("--cascade-checkpoints", t.cascade.checkpoints,
                "reject only after 4, 8, 16, ... weak classifiers (the loss budget shared by fewer stages)");
  cmd->add_flag("--cascade-stages", t.cascade.stages,
                "a cascade of stages trained into the boosting (after 4, 8, 16, ... weak classifiers, the boosted "
                "windows below a stage's threshold leave the boosting) instead of the soft cascade set after it");
  cmd->add_option("--stage-loss", t.cascade.stage_loss, "share of the calibration positives each stage may reject")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  cmd->add_option("--early-stage-loss", t.cascade.early_stage_loss,
                  "share of the calibration positives each stage within the first 8 weak classifiers may reject "
                  "(default: --stage-loss)")
      ->check(CLI::Range(0.0, 0.5));
  cmd->add_option("--calibration-every", t.calibration_every,
                  "every n-th training frame calibrates cascade and threshold instead of being boosted")
      ->capture_default_str();
  cmd->add_option("--relative-bins", t.relative_bins,
                  "histograms relative to the window's depth: keep this many bins each side of its own (0: absolute)")
      ->check(CLI::Range(0, 24))
      ->capture_default_str();
  cmd->add_option("--histogram-step", t.histogram_step,
                  "integral histogram on every N-th pixel edge, window cells rounded to it; the model keeps N")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_option("--backend", o->backend.name, "backend of histograms, scoring and the feature search: cpu|vulkan|auto (the same model on either)")
      ->check(CLI::IsMember({"cpu", "vulkan", "auto"}))
      ->capture_default_str();
  return [o] { return run_train(*o); };
}

CommandRunner add_train_command(CLI::App& app) {
  CLI::App* train = app.add_subcommand("train", "Train a detector's model on simulated datasets");
  train->require_subcommand(1);
  const CommandRunner rdsf = add_train_rdsf(*train);
  const CommandRunner planview = add_train_planview(*train);
  const CommandRunner slices = add_train_slices(*train);
  const CommandRunner template_asc = add_train_template(*train);
  const CommandRunner thermal = add_train_thermal(*train);
  return [train, rdsf, planview, slices, template_asc, thermal] {
    if (train->got_subcommand("thermal")) return thermal();
    if (train->got_subcommand("planview")) return planview();
    if (train->got_subcommand("slices")) return slices();
    if (train->got_subcommand("template")) return template_asc();
    return rdsf();
  };
}

const CommandRegistration kRegistration("train", add_train_command);

}  // namespace
}  // namespace vkp::cli
