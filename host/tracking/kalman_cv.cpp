#include "host/tracking/kalman_cv.h"

#include <Eigen/LU>

namespace vkp::tracking {

KalmanCv::KalmanCv(const Eigen::Vector2d& position, const Eigen::Matrix2d& position_cov, double velocity_sigma) {
  x_ << position, 0, 0;
  p_.setZero();
  p_.topLeftCorner<2, 2>() = position_cov;
  p_.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * velocity_sigma * velocity_sigma;
}

void KalmanCv::predict(double dt, double accel_sigma) {
  if (dt <= 0) return;
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = dt;
  // Discrete white-noise acceleration: per axis q·[dt⁴/4, dt³/2; dt³/2, dt²].
  const double q = accel_sigma * accel_sigma;
  Eigen::Matrix4d noise = Eigen::Matrix4d::Zero();
  for (int a = 0; a < 2; ++a) {
    noise(a, a) = q * dt * dt * dt * dt / 4;
    noise(a, a + 2) = noise(a + 2, a) = q * dt * dt * dt / 2;
    noise(a + 2, a + 2) = q * dt * dt;
  }
  x_ = f * x_;
  p_ = f * p_ * f.transpose() + noise;
}

double KalmanCv::mahalanobis2(const Eigen::Vector2d& z, const Eigen::Matrix2d& r) const {
  const Eigen::Vector2d e = z - position();
  return e.dot(innovation_cov(r).inverse() * e);
}

void KalmanCv::update(const Eigen::Vector2d& z, const Eigen::Matrix2d& r) {
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, 0) = h(1, 1) = 1;
  const Eigen::Matrix<double, 4, 2> k = p_ * h.transpose() * innovation_cov(r).inverse();
  x_ += k * (z - position());
  // Joseph form: stays symmetric and positive definite under rounding.
  const Eigen::Matrix4d a = Eigen::Matrix4d::Identity() - k * h;
  p_ = a * p_ * a.transpose() + k * r * k.transpose();
}

}  // namespace vkp::tracking
