// Which sampled points lie on a plane, and the plane that fits them best, allowing for depth
// noise that grows with distance: shared by the floor estimator and the floor tracker.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/geometry/depth_noise.h"
#include "engine/floor/depth_samples.h"

namespace vkp {

// A point p read at depth z lies on the plane n·p + d = 0 (|n| = 1) when
//   |n·p + d| <= sigmas * sqrt(roughness² + (sigma(z) · n·p / z)²).
// Noise moves a reading along its ray p/z, and a step e along that ray moves it e·|n·p|/z off
// the plane: little for the grazing rays that see a distant floor, which is why the floor keeps a
// tight band at 5 m where sigma(z) alone is 4 cm. roughness covers what is not sensor noise:
// floors are flat to a few millimetres over a room and a depth camera's calibration leaves a few
// millimetres of low-frequency error; 5 mm at 3 sigmas gives a 1.5 cm band close up.
//
// A point supports the plane when it is on it and its local normal (DepthSamples) is within
// normal_tolerance_deg of the plane's: a plane cut through a wall, a person and the floor has
// points on it along those cuts, but their normals disagree with it, so it gets no support. At
// 3 m noise tilts a sampled floor normal by a few degrees, at 6 m by 10-20: 30 deg keeps those.
struct InlierBand {
  double roughness_m = 0.005;
  double sigmas = 3.0;
  DepthNoiseModel noise;
  double normal_tolerance_deg = 30;
};

struct PlaneFit {
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // unit normal, on the side of the plane refined from
  std::size_t inliers = 0;
  std::size_t support = 0;
  double rms_m = 0;  // root-mean-square distance of the supporters from the plane
};

class PlaneBand {
 public:
  // Keeps a reference to samples: they must outlive the band.
  PlaneBand(const DepthSamples& samples, const InlierBand& band);

  std::size_t size() const { return s_.size(); }
  // Samples on the plane.
  std::size_t count(const Eigen::Vector4d& plane) const;
  // Samples on the plane whose normal agrees with it, and their indices.
  std::size_t support(const Eigen::Vector4d& plane) const;
  std::vector<uint32_t> supporters(const Eigen::Vector4d& plane) const;
  // Weighted total least squares on the plane's supporters, repeated on the new plane's
  // supporters until their number stops changing or max_rounds pass; nullopt with fewer than 3.
  // Weights are 1 / each point's variance off the plane (the maximum-likelihood plane for that
  // noise), so a near floor point counts up to 5x a far one. Only supporters are fitted: the
  // foot of a wall lies within the band but is not floor. Over 20 noise draws of three ray-cast
  // rooms this fit's mean height error was -0.5..0.0 cm; subtracting the expected scatter of
  // along-the-ray noise (a Kanatani-style bias correction) made it +0.1..+0.8 cm, so it is not done.
  std::optional<PlaneFit> refine(const Eigen::Vector4d& plane, int max_rounds = 6) const;
  // Inliers, support and rms (over the supporters) of a plane as it is.
  PlaneFit describe(const Eigen::Vector4d& plane) const;

 private:
  bool inlier(std::size_t i, const Eigen::Vector4f& plane) const;
  bool agrees(std::size_t i, const Eigen::Vector4f& plane) const;
  double variance_scale(std::size_t i, const Eigen::Vector4d& plane) const;

  const DepthSamples& s_;
  float base_ = 0;                 // (sigmas · roughness)²
  float min_cos_ = 0;              // cos(normal_tolerance_deg)
  std::vector<float> depth_term_;  // (sigmas · sigma(z) / z)² per sample
};

}  // namespace vkp
