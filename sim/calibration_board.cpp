#include "sim/calibration_board.h"

#include <cmath>
#include <optional>

#include "engine/core/error.h"
#include "sim/random.h"

namespace vkp::sim {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kDeg = M_PI / 180.0;
constexpr int kGridCols = 4, kGridRows = 3;
// The part of the thermal image the board centres are spread over, as a fraction of each side.
constexpr double kImageMargin = 0.12;
// Markers seen more obliquely than this (cosine of the angle between ray and board normal) are
// not located reliably and are left out, as a marker detector would.
constexpr double kMinCosIncidence = 0.3;

bool inside(const Intrinsics& k, const Vector2d& px) {
  return px.x() >= 0 && px.y() >= 0 && px.x() < k.width && px.y() < k.height;
}

Vector2d pinhole(const Intrinsics& k, const Vector3d& p) {
  return {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
}

Pose board_pose(const CameraSetup& setup, const CalibrationBoardParams& p, int k, std::mt19937_64& g) {
  const Intrinsics& t = setup.thermal->camera.intrinsics();
  const double cell_u = (k % kGridCols + uniform(g, 0.0, 1.0)) / kGridCols;
  const double cell_v = ((k / kGridCols) % kGridRows + uniform(g, 0.0, 1.0)) / kGridRows;
  const double u = t.width * (kImageMargin + (1 - 2 * kImageMargin) * cell_u);
  const double v = t.height * (kImageMargin + (1 - 2 * kImageMargin) * cell_v);
  const double z = uniform(g, p.near_m, p.far_m);
  const Vector3d in_thermal((u - t.cx) / t.fx * z, (v - t.cy) / t.fy * z, z);
  Pose board;
  board.rotation = (Eigen::AngleAxisd(uniform(g, -p.max_roll_deg, p.max_roll_deg) * kDeg, Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(uniform(g, -p.max_tilt_deg, p.max_tilt_deg) * kDeg, Vector3d::UnitY()) *
                    Eigen::AngleAxisd(uniform(g, -p.max_tilt_deg, p.max_tilt_deg) * kDeg, Vector3d::UnitX()))
                       .toRotationMatrix();
  board.translation = setup.thermal->to_thermal.inverse().apply(in_thermal);
  return board;
}

// One marker as the sensors see it; nullopt when it is outside a view or seen too obliquely.
std::optional<ThermalCorrespondence> measure(const CameraSetup& setup, const CalibrationBoardParams& p,
                                             const Pose& board, const Vector3d& marker, std::mt19937_64& noise) {
  const Vector3d x = board.apply(marker);
  const Vector3d xt = setup.thermal->to_thermal.apply(x);
  if (x.z() <= 0 || xt.z() <= 0) return std::nullopt;
  if (std::abs(x.normalized().dot(board.rotation.col(2))) < kMinCosIncidence) return std::nullopt;
  const Intrinsics& k = setup.stereo->left.intrinsics();
  const double f = k.fx, baseline = setup.stereo->baseline_m;
  const Vector2d left = pinhole(k, x);
  const Vector2d right(left.x() - f * baseline / x.z(), left.y());
  const Vector2d thermal = pinhole(setup.thermal->camera.intrinsics(), xt);
  if (!inside(k, left) || !inside(k, right) || !inside(setup.thermal->camera.intrinsics(), thermal)) return std::nullopt;
  const double ul = left.x() + p.stereo_sigma_px * gaussian(noise);
  const double vl = left.y() + p.stereo_sigma_px * gaussian(noise);
  const double ur = right.x() + p.stereo_sigma_px * gaussian(noise);
  const double z = f * baseline / (ul - ur);
  ThermalCorrespondence c;
  c.stereo = {(ul - k.cx) * z / f, (vl - k.cy) * z / k.fy, z};
  c.pixel = thermal + p.thermal_sigma_px * Vector2d(gaussian(noise), gaussian(noise));
  return c;
}

}  // namespace

std::vector<Pose> board_poses(const CameraSetup& setup, const CalibrationBoardParams& p, uint64_t seed) {
  require(setup.thermal.has_value(), "board_poses setup: no thermal camera");
  std::mt19937_64 g = make_rng(seed, kWholeRun, Stream::kBoard);
  std::vector<Pose> out;
  for (int k = 0; k < p.poses; ++k) out.push_back(board_pose(setup, p, k, g));
  return out;
}

std::vector<ThermalCorrespondence> board_correspondences(const CameraSetup& setup, const CalibrationBoardParams& p,
                                                         uint64_t seed) {
  require(setup.stereo.has_value() && setup.thermal.has_value(),
          "board_correspondences setup: needs a stereo rig and a thermal camera");
  std::mt19937_64 noise = make_rng(seed, kWholeRun, Stream::kBoardNoise);
  std::vector<ThermalCorrespondence> out;
  for (const Pose& board : board_poses(setup, p, seed)) {
    for (int r = 0; r < p.rows; ++r) {
      for (int c = 0; c < p.cols; ++c) {
        const Vector3d marker((c - (p.cols - 1) / 2.0) * p.pitch_m, (r - (p.rows - 1) / 2.0) * p.pitch_m, 0);
        if (auto m = measure(setup, p, board, marker, noise)) out.push_back(*m);
      }
    }
  }
  return out;
}

}  // namespace vkp::sim
