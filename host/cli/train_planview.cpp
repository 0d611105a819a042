#include "host/cli/train_planview.h"

#include <iostream>
#include <memory>

#include "engine/core/error.h"
#include "host/backend_factory.h"
#include "host/cli/train_outputs.h"
#include "train/planview/planview_trainer.h"

namespace vkp::cli {

namespace {

struct Options {
  planview::TrainOptions train;
  std::string out;
  BackendChoice backend{"cpu"};
};

void print_summary(const nlohmann::json& r) {
  std::cout << "segmentation: threshold " << r["segmentation"]["threshold_m2"] << " m^2 per cell, "
            << r["segmentation"]["people_with_a_blob"] << " of the people with a blob of their own\n"
            << "samples: " << r["samples"]["counts"].dump() << "\n"
            << "svm: C " << r["svm"]["c"] << ", gamma " << r["svm"]["gamma"] << ", " << r["svm"]["support_vectors"]
            << " support vectors\n";
  if (r.contains("held_out_evaluation"))
    std::cout << "held-out confusion (truth: predicted): " << r["held_out_evaluation"]["confusion"].dump() << "\n";
  std::cout << r["total_seconds"] << " s in all\n";
}

int run(const Options& o) {
  const auto backend = make_backend(o.backend);
  const planview::TrainResult r = planview::train_planview(*backend, o.train, &std::cerr);
  write_model_and_report(o.out, [&](const std::string& path) { planview::write_model(path, r.model); }, r.report);
  print_summary(r.report);
  return 0;
}

}  // namespace

CommandRunner add_train_planview(CLI::App& train) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = train.add_subcommand("planview", "Plan-view segmentation and Fourier-descriptor SVM (seed 004)");
  auto& t = o->train;
  cmd->add_option("--data", t.data, "training dataset folders (vkpeople simulate --out)")->required()->expected(1, -1);
  cmd->add_option("--out", o->out, "model file to write (JSON); the report goes to MODEL.report.json")
      ->required()
      ->check(writable_output_file());
  cmd->add_option("--held-out", t.held_out, "evaluation dataset folders (other seeds): the confusion matrix")
      ->expected(1, -1);
  cmd->add_option("--folds", t.folds, "cross-validation folds choosing the SVM's C and gamma")
      ->check(CLI::Range(2, 20))
      ->capture_default_str();
  cmd->add_option("--seed", t.seed, "seed of the folds")->capture_default_str();
  cmd->add_option("--frame-step", t.frame_step, "use every n-th frame")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--backend", o->backend.name, "backend of the density image: cpu|vulkan|auto (the same model on either)")
      ->check(CLI::IsMember({"cpu", "vulkan", "auto"}))
      ->capture_default_str();
  return [o] { return run(*o); };
}

}  // namespace vkp::cli
