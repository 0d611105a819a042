#include "host/tracking/kalman_cv.h"

#include <algorithm>
#include <cmath>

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

namespace {

constexpr double kPi = 3.14159265358979323846;

double wrapped(double a) { return std::remainder(a, 2 * kPi); }

// The bearing's Jacobian at position p seen from the sensor: [-dy/r², dx/r², 0, 0].
Eigen::Matrix<double, 1, 4> bearing_jacobian(const Eigen::Vector2d& p, const Eigen::Vector2d& sensor) {
  const Eigen::Vector2d d = p - sensor;
  const double r2 = std::max(d.squaredNorm(), 1e-6);
  Eigen::Matrix<double, 1, 4> h = Eigen::Matrix<double, 1, 4>::Zero();
  h(0, 0) = -d.y() / r2;
  h(0, 1) = d.x() / r2;
  return h;
}

}  // namespace

double KalmanCv::bearing_mahalanobis2(const Eigen::Vector2d& sensor, double bearing, double sigma) const {
  const Eigen::Vector2d d = position() - sensor;
  const auto h = bearing_jacobian(position(), sensor);
  const double s = (h * p_ * h.transpose())(0, 0) + sigma * sigma;
  const double e = wrapped(bearing - std::atan2(d.y(), d.x()));
  return e * e / s;
}

void KalmanCv::update_bearing(const Eigen::Vector2d& sensor, double bearing, double sigma) {
  const Eigen::Vector2d d = position() - sensor;
  const auto h = bearing_jacobian(position(), sensor);
  const double s = (h * p_ * h.transpose())(0, 0) + sigma * sigma;
  const Eigen::Matrix<double, 4, 1> k = p_ * h.transpose() / s;
  x_ += k * wrapped(bearing - std::atan2(d.y(), d.x()));
  const Eigen::Matrix4d a = Eigen::Matrix4d::Identity() - k * h;
  p_ = a * p_ * a.transpose() + k * (sigma * sigma) * k.transpose();
}

}  // namespace vkp::tracking
