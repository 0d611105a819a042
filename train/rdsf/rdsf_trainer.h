// `vkpeople train rdsf`: samples from simulated datasets, Real AdaBoost over all RDSF pairs (the
// search on `backend`), the soft cascade, hard-negative mining on full frames, retraining, the operating threshold and
// a held-out evaluation (docs/methods/rdsf_training.md).
#pragma once
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/kernels/backend.h"
#include "engine/rdsf/rdsf_model.h"
#include "train/rdsf/rdsf_samples.h"
#include "train/rdsf/real_adaboost.h"
#include "train/rdsf/soft_cascade.h"

namespace vkp::rdsf {

struct TrainOptions {
  std::vector<std::string> data;      // training datasets
  std::vector<std::string> held_out;  // evaluation datasets (other seeds); may be empty
  BoostOptions boost;                 // rounds, lut_bins, epsilon
  SampleOptions samples;
  CascadeOptions cascade;
  uint64_t seed = 1;
  double target_fp = 0.01;            // per-window false-positive rate of the operating point
  int mining_rounds = 1;
  int mined_per_frame = 8;            // false positives kept per frame and mining round
  int frame_step = 1;                 // use every n-th frame of the training datasets
  // Every n-th training dataset (every n-th frame when there are fewer than n datasets) is kept
  // out of boosting and calibrates the soft cascade and the mining threshold: on the boosted
  // samples themselves the tables are overconfident, so thresholds set there reject unseen
  // positives.
  int calibration_every = 5;
  // Full frames of the calibration datasets set the detection threshold (detection_threshold.h):
  // a detection within this of a person along the floor is theirs (scripts/evaluate_rdsf's rule).
  double match_distance_m = 0.3;
  int relative_bins = 0;  // Model::relative_bins of the model trained (0: absolute histograms)
  int histogram_step = 1;  // Model::histogram_step of the model trained (1: every pixel edge)
};

struct TrainResult {
  Model model;
  nlohmann::json report;  // what MODEL.report.json holds
};

// Progress lines go to `log` (nullptr: silent).
TrainResult train_rdsf(Backend& backend, const TrainOptions& options, std::ostream* log);

}  // namespace vkp::rdsf
