#include "host/cli/train_slices.h"

#include <iostream>
#include <memory>

#include "engine/core/error.h"
#include "host/backend_factory.h"
#include "host/cli/train_outputs.h"
#include "train/slices/slices_trainer.h"

namespace vkp::cli {

namespace {

struct Options {
  slices::TrainOptions train;
  std::string out;
  BackendChoice backend{"cpu"};
};

void print_summary(const nlohmann::json& r) {
  std::cout << "max_error: " << r["max_error"] << ", max_distance_m: " << r["max_distance_m"] << " (training: " << r["training"]["at_threshold"].dump() << ")\n";
  if (r.contains("held_out_evaluation"))
    std::cout << "held out: precision " << r["held_out_evaluation"]["precision"] << ", recall "
              << r["held_out_evaluation"]["recall"] << "\n";
  std::cout << r["total_seconds"] << " s in all\n";
}

int run(const Options& o) {
  const auto backend = make_backend(o.backend);
  const slices::TrainResult r = slices::train_slices(*backend, o.train, &std::cerr);
  write_model_and_report(o.out, [&](const std::string& path) { slices::write_model(path, r.model); }, r.report);
  print_summary(r.report);
  return 0;
}

}  // namespace

CommandRunner add_train_slices(CLI::App& train) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = train.add_subcommand("slices", "Depth slices and head-shoulder template fit: its error threshold (seed 003)");
  auto& t = o->train;
  cmd->add_option("--data", t.data, "training dataset folders (vkpeople simulate --out)")->required()->expected(1, -1);
  cmd->add_option("--out", o->out, "model file to write (JSON); the report goes to MODEL.report.json")
      ->required()
      ->check(writable_output_file());
  cmd->add_option("--held-out", t.held_out, "evaluation dataset folders (other seeds): precision and recall")
      ->expected(1, -1);
  cmd->add_option("--frame-step", t.frame_step, "use every n-th frame")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--backend", o->backend.name, "backend of the slice kernels: cpu|vulkan|auto (the same model on either)")
      ->check(CLI::IsMember({"cpu", "vulkan", "auto"}))
      ->capture_default_str();
  return [o] { return run(*o); };
}

}  // namespace vkp::cli
