// A stereo–thermal calibration target: a board with a grid of warm markers, shown to the sensor
// head in several poses, and what the two sensors measure of each marker (the correspondences of
// seed 002's calibration, engine/geometry/stereo_thermal_calibration.h).
//
// The markers are placed geometrically rather than rendered: their true pixels follow from the
// board's pose and the cameras' models, and the noise stands for a marker detector's (the sim's
// rendered stereo depth is noise-free, stereo_model.h, so the matching noise is added here).
#pragma once
#include <cstdint>
#include <vector>

#include <vkpeople/geometry.hpp>
#include "engine/geometry/stereo_thermal_calibration.h"

namespace vkp::sim {

struct CalibrationBoardParams {
  int rows = 4, cols = 5;           // markers
  double pitch_m = 0.15;            // between neighbouring markers
  int poses = 12;                   // spread over a 4 x 3 grid of the thermal image
  double near_m = 1.5, far_m = 4.0; // the board centre's depth in the thermal frame
  double max_tilt_deg = 35;         // about the board's horizontal and vertical axes
  double max_roll_deg = 15;         // in its plane
  double stereo_sigma_px = 0.15;    // marker location in each stereo view (disparity: sqrt(2) x)
  double thermal_sigma_px = 0.3;    // marker location in the thermal image
};

// Board-to-left-camera poses: board x, y in its plane, markers at z = 0 around the origin.
std::vector<Pose> board_poses(const CameraSetup& setup, const CalibrationBoardParams& p, uint64_t seed);

// The markers of every pose seen by both stereo views and the thermal camera, each as the stereo
// pair triangulates it from its noisy left and right pixels and with its noisy thermal pixel.
// Requires setup.stereo and setup.thermal.
std::vector<ThermalCorrespondence> board_correspondences(const CameraSetup& setup, const CalibrationBoardParams& p,
                                                         uint64_t seed);

}  // namespace vkp::sim
