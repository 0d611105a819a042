// Camera geometry: pinhole intrinsics with optional OpenCV distortion, rigid poses, a rectified
// stereo rig, a thermal camera registered to the depth/stereo frame, and the floor plane. Camera
// frame as OpenCV/PCL: x right, y down, z forward; lengths in metres, image positions in pixels.
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vkp {


// Pinhole intrinsics of a camera: focal lengths and principal point in pixels, image size in
// pixels (the camera file's fx fy cx cy width height). All zero until set.
struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};


// OpenCV's radial-tangential model (k1, k2, p1, p2, k3), applied to normalised coordinates.
struct Distortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  bool any() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0 || k3 != 0; }
};

// A rigid transform: p_to = rotation * p_from + translation.
struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return rotation * p + translation; }
  Pose inverse() const { return {rotation.transpose(), -(rotation.transpose() * translation)}; }
  Pose then(const Pose& next) const {  // next ∘ this
    return {next.rotation * rotation, next.rotation * translation + next.translation};
  }
};

class PinholeCamera {
 public:
  PinholeCamera() = default;
  explicit PinholeCamera(const Intrinsics& k, std::optional<Distortion> d = std::nullopt) : k_(k), dist_(d) {}

  const Intrinsics& intrinsics() const { return k_; }
  const std::optional<Distortion>& distortion() const { return dist_; }
  int width() const { return k_.width; }
  int height() const { return k_.height; }

  // Pixel of a point in front of the camera (z > 0); nullopt behind it.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p) const;
  // The 3D point at pixel (u, v) whose z is depth (what a depth sensor reports). With
  // distortion, the pixel is undistorted iteratively first.
  Eigen::Vector3d back_project(double u, double v, double depth) const;
  bool inside(const Eigen::Vector2d& px) const {
    return px.x() >= 0 && px.y() >= 0 && px.x() < k_.width && px.y() < k_.height;
  }

 private:
  Eigen::Vector2d undistort_normalised(const Eigen::Vector2d& distorted) const;

  Intrinsics k_;
  std::optional<Distortion> dist_;
};

// A rectified stereo pair: both views share the left camera's intrinsics, the right one sits
// `baseline_m` along +x. disparity d (px) <-> depth z (m): z = fx * baseline / d.
struct StereoRig {
  PinholeCamera left;
  double baseline_m = 0;

  double depth_from_disparity(double d) const { return d > 0 ? left.intrinsics().fx * baseline_m / d : 0.0; }
  double disparity_from_depth(double z) const { return z > 0 ? left.intrinsics().fx * baseline_m / z : 0.0; }
};

// A thermal camera and where it sits: p_thermal = to_thermal.apply(p_depth).
struct ThermalCamera {
  PinholeCamera camera;
  Pose to_thermal;
};

// Everything a camera file can say about a sensor head.
struct CameraSetup {
  PinholeCamera depth;                 // the depth camera, or the stereo rig's left camera
  std::optional<StereoRig> stereo;
  std::optional<ThermalCamera> thermal;
  std::optional<Pose> camera_to_world; // optional extrinsics (e.g. a robot's base frame)
};

// An axis-aligned 3D box in the camera frame and its image box (u, v, w, h) when projected.
struct ImageBox {
  double u = 0, v = 0, w = 0, h = 0;
};


// The floor plane a·x + b·y + c·z + d = 0 in the camera frame (metres), (a, b, c) the unit normal
// pointing up, so that a·x + b·y + c·z + d is a point's height above the floor and d is the
// camera's height (DESIGN.md; PCL writes the same plane with the opposite sign).
struct FloorPlane {
  Eigen::Vector4d coeffs{0, -1, 0, 1};  // level camera 1 m above the floor: up is -y

  Eigen::Vector3d normal() const { return coeffs.head<3>(); }
  double height_of(const Eigen::Vector3d& p) const { return coeffs.head<3>().dot(p) + coeffs[3]; }
  double camera_height() const { return coeffs[3]; }
  // Angle between the optical axis and the floor: 0 for a level camera, positive looking down.
  double tilt_deg() const { return std::asin(std::clamp(coeffs[2], -1.0, 1.0)) * -180.0 / std::numbers::pi; }
  // The point of the floor below p (p moved along the normal).
  Eigen::Vector3d project(const Eigen::Vector3d& p) const { return p - height_of(p) * normal(); }
};

// Where a frame's floor plane came from.
enum class FloorOrigin {
  Given,      // fixed by the caller (DetectorParams::floor)
  Estimated,  // found in this frame
  Reused,     // found in an earlier frame and still supported by this one
  Kept,       // not found in this frame: the last plane (found earlier, or the mount's) kept
  Mount,      // from the camera setup's camera_to_world; no frame has shown the floor yet
  Missing,    // none: the frame has no floor and nothing earlier gave one
};
const char* to_string(FloorOrigin origin);

// The floor in the camera frame from a camera_to_world pose whose world z is up and floor z = 0
// (what `simulate` writes in camera.yml, and how a robot describes a mounted camera).
FloorPlane floor_from_camera_to_world(const Pose& camera_to_world);

}  // namespace vkp
