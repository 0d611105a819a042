// The plan-view detector's model (seed 004): how it segments (the density image and its blobs),
// how it describes a blob (silhouette and Fourier descriptors), and the three-class SVM that
// classifies the descriptors (negative, frontal, profile), with the scaling learned on the
// training features. The SVM is stored as its support vectors and one-against-one decision
// functions, as OpenCV's ml::SVM trains them (train/planview/), and evaluated here without it.
#pragma once
#include <string>
#include <vector>

#include "engine/planview/density_blobs.h"
#include "engine/planview/silhouette.h"

namespace vkp::planview {

// Class indices, in the order of the SVM's labels.
enum PlanViewClass { kNegative = 0, kFrontal = 1, kProfile = 2 };
const char* class_name(int c);

struct DensityParams {
  double cell_m = 0.05;       // the density image's cell (1 / h_res of Algorithm 1)
  double min_height_m = 0.1;  // points counted: above the floor's noise...
  double max_height_m = 2.3;  // ...and below door frames and ceilings
  double max_depth_m = 10.0;  // readings beyond this do not count
};

// f(x) = sum_k alpha_k K(sv[index_k], x) - rho; f > 0 votes for classes[0], else for classes[1].
struct DecisionFunction {
  int classes[2] = {0, 1};
  double rho = 0;
  std::vector<double> alpha;
  std::vector<int> index;
};

struct Svm {
  double gamma = 1;  // K(a, b) = exp(-gamma |a - b|^2) (radial basis)
  std::vector<std::vector<double>> support_vectors;
  std::vector<DecisionFunction> decisions;  // one per pair of classes
  double decision(const DecisionFunction& f, const std::vector<double>& x) const;
};

struct Model {
  DensityParams density;
  BlobParams blobs;
  SilhouetteParams silhouette;
  int contour_samples = 32;        // N of eq. 4; the descriptors are the first N/2 harmonics
  std::vector<double> scale_min;   // per feature: x' = -1 + 2 (x - min) / (max - min)
  std::vector<double> scale_max;
  Svm svm;
  double detection_threshold = 0;  // a blob is a person when its score is above this

  int features() const { return contour_samples / 2; }
  std::vector<double> scaled(const std::vector<double>& f) const;
  // The class the votes of the decision functions pick (ties to the lower class, as OpenCV).
  int classify(const std::vector<double>& scaled_features) const;
  // How strongly the better person class beats the negative class in their pairwise decision:
  // max over frontal and profile of the decision against negative, signed toward the person;
  // `person_class`, when given, gets the class that gives it.
  double person_score(const std::vector<double>& scaled_features, int* person_class = nullptr) const;
  // Throws Error "name: ..." naming the first field at fault.
  void validate(const std::string& name) const;
};

Model read_model(const std::string& path);
Model parse_model(const std::string& json_text, const std::string& name);
void write_model(const std::string& path, const Model& m);

}  // namespace vkp::planview
