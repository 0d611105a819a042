// Where the training windows of one frame stand, and what they are labelled.
//
// Positives: the window at each truth person's floor point (the body centre moved onto the floor
// along its normal), jittered by up to ±jitter_m along both floor axes, `positive_variants` of
// them per person, for people at least `min_visible` visible and not sitting. Negatives: scan
// windows (the detector's own 3D raster scan, so that they come from the distribution the
// detector sees) at least `clearance_m` along the floor from every person; near misses
// near_min_m..near_max_m from a positive person (and no closer than near_min_m to any person);
// and object windows standing under depth pixels 0.3-2.0 m above the floor (furniture, poles,
// plants, mannequins, walls), `clearance_m` from every person. Windows are made by
// Detector::window_at and must pass the scan's image tests, the valid-reading one included;
// positives must pass it counting only pixels inside the depth bins.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include <vkpeople/io.hpp>
#include "engine/rdsf/rdsf_detector.h"

namespace vkp::rdsf {

struct SampleOptions {
  double min_visible = 0.6;   // truth visible fraction needed to be a positive
  int positive_variants = 3;  // jittered windows per person
  double jitter_m = 0.05;
  int scan_negatives = 12;    // per frame
  int near_misses = 1;        // per positive person
  double near_min_m = 0.4, near_max_m = 0.6;
  int object_negatives = 6;   // per frame
  double clearance_m = 0.5;   // no negative closer than this to any person (except near misses)
};

enum class SampleKind : uint8_t { kPositive, kScan, kNearMiss, kObject, kMined };
const char* kind_name(SampleKind k);

struct Sample {
  Window window;
  int8_t label = 0;  // +1 person, -1 not
  SampleKind kind = SampleKind::kScan;
};

// A truth person's floor point and whether it may be a positive (visible enough, standing).
struct TruthOnFloor {
  Eigen::Vector3d floor_point;
  bool positive = false;
};
std::vector<TruthOnFloor> truth_on_floor(const FrameDetections& truth, const FloorPlane& ground,
                                         const SampleOptions& options);

// The distance along the floor from p (on the floor) to the nearest truth person; +inf if none.
double floor_distance_to_people(const Eigen::Vector3d& p, const std::vector<TruthOnFloor>& people);

// The random stream of one frame of one dataset: the same seed gives the same samples.
std::mt19937_64 frame_rng(uint64_t seed, int dataset, int frame);

std::vector<Sample> frame_samples(const Detector& detector, const DepthFrame& frame, const PinholeCamera& camera,
                                  const FloorPlane& ground, const std::vector<TruthOnFloor>& people,
                                  const SampleOptions& options, std::mt19937_64& rng);

// Fraction of the classified part of the window's pixels with a reading (the scan's min_valid
// test), or with a reading inside the model's depth bins when binned_only.
double valid_fraction(const DepthFrame& frame, const Window& window, const Model& model, bool binned_only = false);

}  // namespace vkp::rdsf
