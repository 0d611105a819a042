// `vkpeople train slices`: the depth-slice detector's fit-error threshold (seed 003: "human when
// the error is below a threshold") chosen on simulated training frames, and the detector with it
// scored on held-out sequences (docs/methods/slices.md).
#pragma once
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/kernels/backend.h"
#include "engine/slices/slices_model.h"

namespace vkp::slices {

struct TrainOptions {
  std::vector<std::string> data;      // training datasets
  std::vector<std::string> held_out;  // evaluation datasets (other seeds); may be empty
  int frame_step = 1;                 // use every n-th frame
  Model start;  // everything but the flood fill, the start rule, eq. 4's reading and max_error is kept
  // The flood fills tried, (fixed range, codes): the one whose best threshold gives the highest
  // F1 on the training frames is kept.
  std::vector<std::pair<bool, int>> floods = {{true, 3}, {true, 5}, {false, 2}, {false, 3}};
  // With each, the fit from the most occupied section only (the seed's) and from every peak, and
  // eq. 4 over adjacent bins and over the maxima.
  std::vector<bool> every_peak = {false, true};
  std::vector<bool> over_maxima = {false, true};
  // Then, for the kept setting, the detection distance limits tried (metres along the optical
  // axis; 100: none): the one with the best training F1 is kept (people beyond it still count as
  // missed). The settings are searched at the largest.
  std::vector<double> max_distances = {4, 5, 6, 7, 8, 9, 100};
  double match_m = 0.4;               // a candidate within this of a person along the floor is theirs
  double negative_m = 0.8;            // one this far from everyone is a false alarm
  double min_visible = 0.5;           // people seen less count neither as found nor as missed
};

// A fitted candidate of a training frame: its fit error and whom it stands on.
struct ScoredCandidate {
  double error = 1;
  int person = -1;   // which of the frame's people to find it is (0 .. people-1), or -1
  bool negative = false;  // far from every person
  double distance_m = 0;  // its centre's z, for the distance limit
};

struct FrameCandidates {
  std::vector<ScoredCandidate> candidates;
  int people = 0;  // truth people seen well enough to be found
};

// The threshold on the fit error that maximises F1 = 2 TP / (2 TP + FP + FN) over the frames,
// TP counting each person once (found when any of their candidates' errors is below), FP the
// negative candidates below it; ties to the lower threshold. Its counts in `stats` (tp, fp, fn).
double best_error_threshold(const std::vector<FrameCandidates>& frames, nlohmann::json* stats);

// The distance limit, with its threshold, whose F1 over the frames is best (their candidates
// farther than it dropped, their people still to find), set in model (max_distance_m,
// max_error); ties to the first limit. What each limit gave, for the report.
nlohmann::json choose_max_distance(const std::vector<FrameCandidates>& frames, const std::vector<double>& limits,
                                   Model& model);

struct TrainResult {
  Model model;
  nlohmann::json report;  // what MODEL.report.json holds
};

// Progress lines go to `log` (nullptr: silent).
TrainResult train_slices(Backend& backend, const TrainOptions& options, std::ostream* log);

}  // namespace vkp::slices
