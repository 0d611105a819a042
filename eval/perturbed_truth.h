// Detections made from a truth file the way a detector errs, for measuring a tracker alone: each
// visible person is missed with a probability, the others are moved by Gaussian jitter on the
// floor, and false detections appear at a rate per frame, uniformly over the floor area the
// truth's people cover. Seeded: the same seed gives the same detections.
#pragma once
#include <cstdint>

#include <vkpeople/detections.hpp>

namespace vkp {

struct PerturbOptions {
  double drop = 0.2;            // probability that a visible person is not detected
  double false_per_frame = 0.3;  // mean false detections per frame (Poisson)
  double jitter_m = 0.08;       // standard deviation of the floor position error, per axis
  uint64_t seed = 1;
};

// Needs the truth's ground_plane (Error otherwise). Persons with visible 0 are never detected;
// detections carry score 1, method "perturbed", no id.
DetectionsFile perturb_truth(const DetectionsFile& truth, const PerturbOptions& options, const std::string& name);

}  // namespace vkp
