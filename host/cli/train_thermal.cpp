#include "host/cli/train_thermal.h"

#include <chrono>
#include <iostream>
#include <memory>

#include "engine/core/error.h"
#include "eval/thermal_boxes.h"
#include "host/backend_factory.h"
#include "host/cli/thermal_folds.h"
#include "host/cli/train_outputs.h"
#include "train/sim_datasets.h"
#include "engine/thermal/thermal_detector.h"
#include "train/thermal/fusion_calibration.h"
#include "train/thermal/thermal_trainer.h"

namespace vkp::cli {

namespace {

struct Options {
  std::vector<std::string> data, fusion_calibration;
  std::string annotations;
  std::string hold_out;
  int frame_step = 2;
  int filters = 3;
  std::string out;
  BackendChoice backend{"cpu"};
};

thermal::Part trained(Backend& backend, const std::vector<thermal::LabelledImage>& images, int filters,
                      const char* key, nlohmann::json& report) {
  nlohmann::json part;
  thermal::Part p = thermal::train_part(backend, images, filters, &part, &std::cerr);
  part["images"] = images.size();
  report[key] = part;
  return p;
}

int run(const Options& o) {
  require(!o.data.empty() || !o.annotations.empty(), "--data or --annotations: give the images to learn from");
  require(o.hold_out.empty() || !o.annotations.empty(), "--hold-out: needs --annotations");
  const auto start = std::chrono::steady_clock::now();
  const auto backend = make_backend(o.backend);
  thermal::Model m;
  nlohmann::json report;
  if (!o.data.empty()) {
    std::vector<thermal::LabelledImage> kelvin, intensity;
    for (const SimDataset& d : open_datasets(o.data, "--data"))
      for (thermal::LabelledImage& im : thermal::dataset_images(d, o.frame_step)) {
        thermal::LabelledImage agc = im;
        agc.image = thermal::automatic_gain(im.image);
        kelvin.push_back(std::move(im));
        intensity.push_back(std::move(agc));
      }
    m.radiometric = trained(*backend, kelvin, o.filters, "radiometric", report);
    m.intensity = trained(*backend, intensity, o.filters, "intensity", report);
    m.trained_on = std::to_string(o.data.size()) + " simulated datasets";
    if (!o.fusion_calibration.empty()) {
      nlohmann::json fused;
      m.fusion = thermal::choose_fusion(*backend, open_datasets(o.fusion_calibration, "--fusion-calibration"),
                                        *m.radiometric, 1, 0.02, &fused, &std::cerr);
      report["fusion"] = fused;
    }
  } else {
    const HoldOut h = parse_hold_out(o.hold_out, "--hold-out");
    std::vector<ThermalTruthImage> truth = read_thermal_truth(o.annotations);
    if (h.given) truth = fold_of(std::move(truth), h.fold, h.folds, false);
    m.intensity = trained(*backend, thermal::annotated_images(o.annotations, truth), o.filters, "intensity", report);
    m.trained_on = o.annotations + (o.hold_out.empty() ? "" : " without fold " + o.hold_out);
  }
  report["trained_on"] = m.trained_on;
  report["total_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_model_and_report(o.out, [&](const std::string& path) { thermal::write_model(path, m); }, report);
  if (report.contains("fusion"))
    std::cout << "fusion: eta1 " << m.fusion->eta1 << ", eta2 " << m.fusion->eta2 << "; calibration "
              << report["fusion"]["fused"].dump() << "\n";
  for (const char* key : {"radiometric", "intensity"})
    if (report.contains(key)) std::cout << key << ": training " << report[key]["training_score"].dump() << "\n";
  return 0;
}

}  // namespace

CommandRunner add_train_thermal(CLI::App& train) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = train.add_subcommand("thermal", "Thermal filter bank and blob rules (seed 002 eq. 44, vkpeople thermal)");
  CLI::Option* data = cmd->add_option("--data", o->data, "simulated dataset folders with a thermal camera (robot-thermal): both parts")
      ->expected(1, -1);
  CLI::Option* annotations = cmd->add_option("--annotations", o->annotations,
                  "box annotations of real infrared images (persons.json, as ../shared/data/llvip_dev): the intensity part")
      ->check(CLI::ExistingFile);
  cmd->add_option("--hold-out", o->hold_out, "with --annotations: K/N leaves fold K of N out (image j in fold j % N)");
  cmd->add_option("--frame-step", o->frame_step, "use every n-th frame of the --data sequences")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--filters", o->filters, "filters in the bank (groups of person pixel values)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "model file to write (JSON); the report goes to MODEL.report.json")
      ->required()
      ->check(writable_output_file());
  cmd->add_option("--backend", o->backend.name, "backend of the filter bank: cpu|vulkan|auto")
      ->check(CLI::IsMember({"cpu", "vulkan", "auto"}))
      ->capture_default_str();
  annotations->excludes(data);
  cmd->add_option("--fusion-calibration", o->fusion_calibration,
                  "with --data: stereo + thermal datasets of other seeds on which the fusion's eta1 and eta2 are chosen "
                  "(the most precise pair losing at most 0.02 of the verified segments' recall)")
      ->expected(1, -1)
      ->needs(data);
  return [o] { return run(*o); };
}

}  // namespace vkp::cli
