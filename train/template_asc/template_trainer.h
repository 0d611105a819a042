// `vkpeople train template`: seed 000's model from simulated stereo sequences. The three pose
// templates are the averaged accumulated gradient features of the people the simulator labels
// with each pose; the asc codebook is the 15 codes whose presence best tells person windows from
// the others; the cascade's thresholds are the ones with the best F1 on calibration sequences
// (other seeds). docs/methods/template_asc.md.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/kernels/backend.h"
#include "engine/template_asc/template_model.h"

namespace vkp::tmpl {

struct TrainOptions {
  std::vector<std::string> data;         // templates and codebook from these datasets
  std::vector<std::string> calibration;  // thresholds chosen on these (other seeds)
  int frame_step = 1;                    // every n-th frame of the training data (calibration: every frame)
  Model start;                           // window and asc settings kept; templates, codebook, thresholds learned
  int codebook_size = 15;                // seed 000's
  double template_min_visible = 0.8;     // people averaged into a template
  int min_template_samples = 10;         // a pose seen less often gets no template (an average of a
                                         // handful of people matches clutter as well as people)
  double min_visible = 0.3;              // people seen less are neither to find nor false alarms
  double min_iou = 0.5;                  // a detection box overlapping a person's this much is theirs
  double negative_iou = 0.2;             // a window overlapping everyone less is a negative
  // The gradient images tried, the whole view's (false) and the foreground's (true): each trains
  // its own templates and codebook, and the one with the better calibration F1 is kept.
  std::vector<bool> mask_choices = {false, true};
};

// The template a truth pose label belongs to: 0 front/back, 1 side, 2 walking; -1 none (sitting).
// Poses without a view label (waving, phone, arms out) go by facing_deg.
int pose_class(const std::string& pose, double facing_deg);
const char* pose_class_name(int c);

struct TrainResult {
  Model model;
  nlohmann::json report;
};

// Progress lines go to `log` (nullptr: silent).
TrainResult train_template(Backend& backend, const TrainOptions& options, std::ostream* log);

// The codebook: the `size` codes with the largest (share of person windows holding the code)
// minus (share of negative windows holding it), codes 0 (no foreground) and 511 (all foreground)
// left out; ties to the smaller code. person/negative: per code, the windows holding it.
std::vector<uint16_t> choose_codebook(const std::vector<int>& person, int persons, const std::vector<int>& negative,
                                      int negatives, int size);

}  // namespace vkp::tmpl
