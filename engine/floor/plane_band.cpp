#include "engine/floor/plane_band.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace vkp {

PlaneBand::PlaneBand(const DepthSamples& samples, const InlierBand& band) : s_(samples) {
  base_ = static_cast<float>(band.sigmas * band.sigmas * band.roughness_m * band.roughness_m);
  min_cos_ = static_cast<float>(std::cos(band.normal_tolerance_deg * M_PI / 180));
  depth_term_.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double z = samples.z[i], k = band.sigmas * band.noise.sigma(z) / z;
    depth_term_[i] = static_cast<float>(k * k);
  }
}

// r = n·p + d and n·p = r - d, so the band test needs no square root.
bool PlaneBand::inlier(std::size_t i, const Eigen::Vector4f& p) const {
  const float r = p[0] * s_.x[i] + p[1] * s_.y[i] + p[2] * s_.z[i] + p[3], q = r - p[3];
  return r * r <= base_ + depth_term_[i] * q * q;
}

// NaN normals (no neighbours) compare false: such points support nothing.
bool PlaneBand::agrees(std::size_t i, const Eigen::Vector4f& p) const {
  return p[0] * s_.nx[i] + p[1] * s_.ny[i] + p[2] * s_.nz[i] >= min_cos_;
}

// RANSAC calls this once per hypothesis: one flat pass over the arrays, with no branches, so the
// compiler can keep it in vector registers.
std::size_t PlaneBand::support(const Eigen::Vector4d& plane) const {
  const float a = static_cast<float>(plane[0]), b = static_cast<float>(plane[1]), c = static_cast<float>(plane[2]),
              d = static_cast<float>(plane[3]);
  const float *x = s_.x.data(), *y = s_.y.data(), *z = s_.z.data(), *t = depth_term_.data();
  const float *nx = s_.nx.data(), *ny = s_.ny.data(), *nz = s_.nz.data();
  const float base = base_, min_cos = min_cos_;  // locals: members could alias the arrays
  const std::size_t size = s_.size();
  uint32_t n = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const float r = a * x[i] + b * y[i] + c * z[i] + d, q = r - d;
    const bool on = r * r <= base + t[i] * q * q;
    const bool agrees = a * nx[i] + b * ny[i] + c * nz[i] >= min_cos;
    n += static_cast<uint32_t>(on & agrees);
  }
  return n;
}

std::size_t PlaneBand::count(const Eigen::Vector4d& plane) const {
  const Eigen::Vector4f p = plane.cast<float>();
  std::size_t n = 0;
  for (std::size_t i = 0; i < s_.size(); ++i) n += inlier(i, p);
  return n;
}

std::vector<uint32_t> PlaneBand::supporters(const Eigen::Vector4d& plane) const {
  const Eigen::Vector4f p = plane.cast<float>();
  std::vector<uint32_t> out;
  for (std::size_t i = 0; i < s_.size(); ++i)
    if (inlier(i, p) && agrees(i, p)) out.push_back(static_cast<uint32_t>(i));
  return out;
}

// The band's half-width squared at point i: sigmas² times the point's variance off the plane.
double PlaneBand::variance_scale(std::size_t i, const Eigen::Vector4d& plane) const {
  const double q = plane[0] * s_.x[i] + plane[1] * s_.y[i] + plane[2] * s_.z[i];
  return base_ + depth_term_[i] * q * q;
}

std::optional<PlaneFit> PlaneBand::refine(const Eigen::Vector4d& plane, int max_rounds) const {
  Eigen::Vector4d current = plane / plane.head<3>().norm();
  std::size_t previous = 0;
  for (int round = 0; round < max_rounds; ++round) {
    const Eigen::Vector4f pf = current.cast<float>();
    double w_sum = 0;
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    Eigen::Matrix3d mm = Eigen::Matrix3d::Zero();
    std::size_t n = 0;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      if (!inlier(i, pf) || !agrees(i, pf)) continue;  // the foot of a wall is near a floor, not on it
      const Eigen::Vector3d p(s_.x[i], s_.y[i], s_.z[i]);
      const double w = 1.0 / variance_scale(i, current);
      w_sum += w;
      m += w * p;
      mm.noalias() += w * p * p.transpose();
      ++n;
    }
    if (n < 3) return std::nullopt;
    if (n == previous) break;  // the same points give the same plane
    previous = n;
    const Eigen::Vector3d c = m / w_sum;
    const Eigen::Matrix3d scatter = mm / w_sum - c * c.transpose();
    Eigen::Vector3d normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
    if (normal.dot(current.head<3>()) < 0) normal = -normal;
    current << normal, -normal.dot(c);
  }
  return describe(current);
}

PlaneFit PlaneBand::describe(const Eigen::Vector4d& plane) const {
  PlaneFit fit;
  fit.plane = plane;
  const Eigen::Vector4f pf = plane.cast<float>();
  double sq = 0;
  for (std::size_t i = 0; i < s_.size(); ++i) {
    if (!inlier(i, pf)) continue;
    ++fit.inliers;
    if (!agrees(i, pf)) continue;
    const double r = plane.head<3>().dot(Eigen::Vector3d(s_.x[i], s_.y[i], s_.z[i])) + plane[3];
    sq += r * r;
    ++fit.support;
  }
  fit.rms_m = fit.support ? std::sqrt(sq / fit.support) : 0.0;
  return fit;
}

}  // namespace vkp
