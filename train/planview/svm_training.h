// The SVM of seed 004 §2.4: features scaled to [-1, 1] per dimension (the scaling learned on the
// training set), a radial-basis C-SVM over the three classes trained by OpenCV's ml::SVM with
// C and gamma chosen by k-fold cross-validation (trainAuto), exported as the model's support
// vectors and decision functions.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "engine/planview/planview_model.h"
#include "train/planview/planview_samples.h"

namespace vkp::planview {

using Confusion = std::array<std::array<int, 3>, 3>;  // [truth class][predicted class]

struct SvmTraining {
  double c = 0, gamma = 0;
  int folds = 5;
  int support_vectors = 0;
  // Samples whose class the exported model (planview::Model::classify, its numbers rounded to 6
  // decimals) and OpenCV's predict disagree on: near 0 unless the export is wrong.
  int export_disagreements = 0;
  Confusion training{};  // the trained model on its own samples
};

// Sets model.scale_min/max and model.svm from the samples (every class must be present).
// Deterministic for a given seed (OpenCV's fold split draws from cv::theRNG, seeded here).
SvmTraining train_svm(const std::vector<Sample>& samples, int folds, uint64_t seed, Model& model);

// The model's classification of the samples against their labels.
Confusion confusion_of(const Model& model, const std::vector<Sample>& samples);

}  // namespace vkp::planview
