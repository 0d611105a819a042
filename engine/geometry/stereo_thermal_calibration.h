// Seed 002's stereo–thermal calibration (eqs. 46–63, docs/methods/stereo_thermal.md): the pose of
// the thermal camera relative to the stereo rig's left camera and the thermal focal length, from
// 3D points the stereo pair measured and the thermal pixels where the same points appear.
//
// Model: p_thermal = R·p_stereo + t, u = f·x_t/z_t + cx, v = f·y_t/z_t + cy (one focal length,
// square pixels, no skew, no distortion), both frames x right, y down, z forward, metres.
#pragma once
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <vkpeople/geometry.hpp>

namespace vkp {

// One calibration target seen by both sensors.
struct ThermalCorrespondence {
  Eigen::Vector3d stereo;  // in the stereo (left camera) frame, metres, z > 0
  Eigen::Vector2d pixel;   // where the thermal camera images it, pixels
};

// A registration of the thermal camera to the stereo frame.
struct ThermalRegistration {
  Pose to_thermal;                           // p_thermal = to_thermal.apply(p_stereo)
  double focal = 0;                          // pixels
  Eigen::Vector2d principal_point{0, 0};     // cx, cy, pixels
  double rms_px = 0;                         // reprojection error over the correspondences
};

struct StereoThermalCalibration {
  ThermalRegistration refined;  // the linear solution refined by Levenberg–Marquardt
  ThermalRegistration linear;   // the seed's linear solution (eqs. 50–63)
  bool principal_point_given = false;  // false: estimated (DLT) and refined with the rest
};

// The fewest correspondences the calibration accepts: the seed's G needs 7 for rank 7, and one
// more leaves a residual that says whether the points agree.
inline constexpr int kMinThermalCorrespondences = 8;

// Throws Error naming the problem (and the correspondence) when there are fewer than
// kMinThermalCorrespondences, a value is not finite, a point is not in front of the stereo camera,
// or the points are coplanar (or collinear), which leaves G without a unique null direction.
void check_thermal_correspondences(const std::vector<ThermalCorrespondence>& points);

// The seed's method for a known principal point: G·h = 0 under two unit-norm constraints, the
// rows made a rotation, then t_z and f by linear least squares. Throws Error as
// check_thermal_correspondences does, and when the points fall behind the thermal camera.
ThermalRegistration calibrate_stereo_thermal_linear(const std::vector<ThermalCorrespondence>& points,
                                                    const Eigen::Vector2d& principal_point);

// Levenberg–Marquardt on the thermal reprojection error over the rotation, the translation, the
// focal length and, when refine_principal_point, the principal point; starts from `initial`.
ThermalRegistration refine_stereo_thermal(const std::vector<ThermalCorrespondence>& points,
                                          const ThermalRegistration& initial, bool refine_principal_point = false);

// A principal point from the correspondences alone: the DLT camera matrix's (no principal point
// known in advance). Throws Error as check_thermal_correspondences does.
Eigen::Vector2d estimate_thermal_principal_point(const std::vector<ThermalCorrespondence>& points);

// The whole calibration: the principal point given or estimated, the linear solution, refined.
StereoThermalCalibration calibrate_stereo_thermal(const std::vector<ThermalCorrespondence>& points,
                                                  const std::optional<Eigen::Vector2d>& principal_point);

// Root-mean-square distance, pixels, between the thermal pixels and the registration's projections.
double thermal_reprojection_rms(const std::vector<ThermalCorrespondence>& points, const ThermalRegistration& r);

}  // namespace vkp
