// A constant-velocity Kalman filter on the floor plane: state (x, y, vx, vy) in metres and m/s,
// driven by white-noise acceleration, so that the process noise grows with the real time step
// (seconds), not with the number of frames.
#pragma once
#include <Eigen/Core>

namespace vkp::tracking {

class KalmanCv {
 public:
  // Starts at `position` with covariance `position_cov` and an unknown velocity of standard
  // deviation `velocity_sigma` (m/s) along each axis.
  KalmanCv(const Eigen::Vector2d& position, const Eigen::Matrix2d& position_cov, double velocity_sigma);

  // Moves the state dt seconds ahead; `accel_sigma` (m/s²) is the white-noise acceleration.
  void predict(double dt, double accel_sigma);
  // The innovation covariance of a measurement of the position with covariance R.
  Eigen::Matrix2d innovation_cov(const Eigen::Matrix2d& r) const { return p_.topLeftCorner<2, 2>() + r; }
  // Squared Mahalanobis distance of z from the predicted position under S = innovation_cov(R).
  double mahalanobis2(const Eigen::Vector2d& z, const Eigen::Matrix2d& r) const;
  // The Kalman update with the position measurement z of covariance R.
  void update(const Eigen::Vector2d& z, const Eigen::Matrix2d& r);
  // A bearing measured from `sensor` (radians, atan2 of the offset along y and along x), as an
  // extended Kalman filter takes it: linearised at the predicted position.
  double bearing_mahalanobis2(const Eigen::Vector2d& sensor, double bearing, double sigma) const;
  void update_bearing(const Eigen::Vector2d& sensor, double bearing, double sigma);

  Eigen::Vector2d position() const { return x_.head<2>(); }
  Eigen::Vector2d velocity() const { return x_.tail<2>(); }
  const Eigen::Matrix4d& covariance() const { return p_; }

 private:
  Eigen::Vector4d x_;
  Eigen::Matrix4d p_;
};

}  // namespace vkp::tracking
