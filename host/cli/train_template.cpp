#include "host/cli/train_template.h"

#include <chrono>
#include <iostream>
#include <memory>

#include "host/backend_factory.h"
#include "host/cli/train_outputs.h"
#include "train/template_asc/template_trainer.h"

namespace vkp::cli {

namespace {

struct Options {
  tmpl::TrainOptions train;
  std::string out;
  BackendChoice backend{"cpu"};
};

void print_summary(const nlohmann::json& r) {
  const nlohmann::json& c = r["calibration"];
  std::cout << "templates: " << r["training"]["template_samples"].dump() << ", codebook of "
            << r["training"]["codebook"].size() << " codes\n"
            << "calibration: both " << c["both"].dump() << "\n  template only " << c["template_only"].dump()
            << "\n  asc only " << c["asc_only"].dump() << "\n"
            << r["total_seconds"] << " s in all\n";
}

int run(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  const auto backend = make_backend(o.backend);
  tmpl::TrainResult r = tmpl::train_template(*backend, o.train, &std::cerr);
  r.report["total_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_model_and_report(o.out, [&](const std::string& path) { tmpl::write_model(path, r.model); }, r.report);
  print_summary(r.report);
  return 0;
}

}  // namespace

CommandRunner add_train_template(CLI::App& train) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = train.add_subcommand(
      "template", "Gradient templates, asc codebook and cascade thresholds on stereo datasets (seed 000)");
  auto& t = o->train;
  cmd->add_option("--data", t.data, "training dataset folders (vkpeople simulate --scenario overhead --out)")
      ->required()
      ->expected(1, -1);
  cmd->add_option("--calibration", t.calibration,
                  "dataset folders of other seeds on which the thresholds th1, th2 and the minimum support are chosen")
      ->required()
      ->expected(1, -1);
  cmd->add_option("--out", o->out, "model file to write (JSON); the report goes to MODEL.report.json")
      ->required()
      ->check(writable_output_file());
  cmd->add_option("--decimation", t.start.windows.decimation,
                  "scan the views at 1/N of their resolution (seed 000 worked at 320x240); the detector follows the model")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  cmd->add_option("--frame-step", t.frame_step, "use every n-th frame of the --data sequences (calibration: all)")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--backend", o->backend.name, "backend of the detector's kernels: cpu|vulkan|auto (the same model on either)")
      ->check(CLI::IsMember({"cpu", "vulkan", "auto"}))
      ->capture_default_str();
  return [o] { return run(*o); };
}

}  // namespace vkp::cli
