// `vkpeople train planview`: the plan-view detector's segmentation threshold chosen on the
// training frames, its blobs labelled from the truth (planview_samples.h), the three-class SVM
// with C and gamma by cross-validation (svm_training.h), and seed 004's Table 4 (the confusion
// matrix) on held-out sequences (docs/methods/planview.md).
#pragma once
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/kernels/backend.h"
#include "engine/planview/planview_model.h"
#include "train/planview/planview_samples.h"

namespace vkp::planview {

struct TrainOptions {
  std::vector<std::string> data;      // training datasets
  std::vector<std::string> held_out;  // evaluation datasets (other seeds); may be empty
  int folds = 5;                      // seed 004: five-fold cross-validation
  uint64_t seed = 1;
  int frame_step = 1;                 // use every n-th frame
  LabelOptions labels;
  // Segmentation thresholds tried (square metres per cell); the one that gives the most people
  // a blob of their own on the training frames is kept.
  std::vector<double> thresholds = {0.002, 0.003, 0.004, 0.006, 0.009, 0.013};
};

struct TrainResult {
  Model model;
  nlohmann::json report;  // what MODEL.report.json holds
};

// Progress lines go to `log` (nullptr: silent).
TrainResult train_planview(Backend& backend, const TrainOptions& options, std::ostream* log);

}  // namespace vkp::planview
