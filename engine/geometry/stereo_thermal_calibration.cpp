#include "engine/geometry/stereo_thermal_calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "engine/core/error.h"

// The seed writes depth along x and the thermal pixel as (yh, zh) (eq. 47). Its axes map onto
// ours as seed (x, y, z) -> our (z, x, y), and yh, zh -> u - cx, v - cy, so its row 3 of R and t3
// (h1..h4) are our y row and t_y, and its row 2 and t2 (h5..h8) our x row and t_x.

namespace vkp {

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat8 = Eigen::Matrix<double, 8, 8>;

// Below this ratio of the point cloud's thinnest to its widest extent the points are taken as
// coplanar: a board seen in one pose, whose G has a second null direction (the seed's rank-7
// condition fails).
constexpr double kCoplanarRatio = 1e-3;
// Levenberg–Marquardt stops after this many iterations or when a step changes the cost by less
// than this fraction.
constexpr int kMaxLmIterations = 200;
constexpr double kLmRelativeDecrease = 1e-14;
constexpr int kMaxNewtonIterations = 30;

std::string point_name(std::size_t i) { return "correspondence " + std::to_string(i + 1); }

bool finite(const ThermalCorrespondence& c) { return c.stereo.allFinite() && c.pixel.allFinite(); }

Vec3 centroid(const std::vector<ThermalCorrespondence>& points) {
  Vec3 c = Vec3::Zero();
  for (const auto& p : points) c += p.stereo;
  return c / static_cast<double>(points.size());
}

// The singular values of the centred cloud, widest first.
Vec3 spread(const std::vector<ThermalCorrespondence>& points) {
  const Vec3 c = centroid(points);
  Mat3 s = Mat3::Zero();
  for (const auto& p : points) s += (p.stereo - c) * (p.stereo - c).transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(s);
  return eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().reverse();
}

// ---- the seed's linear solution -------------------------------------------------------------

// G of eq. 51 in our axes, h = [r_y, t_y, r_x, t_x]; pixels centred on the principal point and
// divided by `scale`, which scales G as a whole and so leaves its minimiser alone.
Mat8 normal_matrix(const std::vector<ThermalCorrespondence>& points, const Vec2& pp, double scale) {
  Mat8 a = Mat8::Zero();
  for (const auto& c : points) {
    const Vec2 q = (c.pixel - pp) / scale;
    Eigen::Matrix<double, 8, 1> g;
    g << q.x() * c.stereo, q.x(), -q.y() * c.stereo, -q.y();
    a += g * g.transpose();
  }
  return a;
}

// hᵀAh with the two translation entries (h4, h8) eliminated: for rows a = [r_y, r_x] the best
// [t_y, t_x] is t_of_rows·a (eq. 57 for i = 4, 8), and aᵀ·m·a is what is left of eq. 52.
struct ReducedProblem {
  Mat6 m;
  Eigen::Matrix<double, 2, 6> t_of_rows;
};

ReducedProblem reduce(const Mat8& a) {
  constexpr int rows[6] = {0, 1, 2, 4, 5, 6}, ts[2] = {3, 7};
  Mat6 aaa;
  Eigen::Matrix<double, 6, 2> aat;
  Eigen::Matrix2d att;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) aaa(i, j) = a(rows[i], rows[j]);
    for (int j = 0; j < 2; ++j) aat(i, j) = a(rows[i], ts[j]);
  }
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) att(i, j) = a(ts[i], ts[j]);
  const Eigen::LDLT<Eigen::Matrix2d> ldlt(att);
  require(ldlt.info() == Eigen::Success && att.determinant() > 1e-12 * att.squaredNorm(),
          "stereo-thermal calibration: degenerate input: the thermal pixels lie on a line");
  ReducedProblem r;
  r.t_of_rows = -ldlt.solve(aat.transpose());
  r.m = aaa + aat * r.t_of_rows;
  return r;
}

Vec6 unit_halves(Vec6 a) {
  a.head<3>().normalize();
  a.tail<3>().normalize();
  return a;
}

// Newton's method on the Lagrange conditions (eqs. 57–59, with h4 and h8 eliminated):
// (m + diag(λ1·I, λ2·I))·a = 0, |a1| = |a2| = 1, from m's smallest eigenvector with each half
// scaled to unit length (exact without noise, where that eigenvector is h itself). The KKT matrix
// is regular at the minimum, so Newton converges quadratically; this replaces the seed's
// large-scale trust-region solver, which is overkill for eight unknowns.
Vec6 minimise_on_unit_rows(const Mat6& m) {
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(m);
  const Vec6 e = eig.eigenvectors().col(0);
  require(e.head<3>().norm() > 1e-3 && e.tail<3>().norm() > 1e-3,
          "stereo-thermal calibration: degenerate input: no rotation fits the correspondences");
  const Vec6 start = unit_halves(e);
  Vec6 a = start;
  Eigen::Vector2d lambda(-a.head<3>().dot((m * a).head<3>()), -a.tail<3>().dot((m * a).tail<3>()));
  for (int it = 0; it < kMaxNewtonIterations; ++it) {
    Mat8 j = Mat8::Zero();
    Eigen::Matrix<double, 8, 1> f;
    j.topLeftCorner<6, 6>() = m;
    j.diagonal().head<3>().array() += lambda[0];
    j.diagonal().segment<3>(3).array() += lambda[1];
    j.block<3, 1>(0, 6) = a.head<3>();
    j.block<3, 1>(3, 7) = a.tail<3>();
    j.bottomLeftCorner<2, 6>() = j.topRightCorner<6, 2>().transpose();
    f.head<6>() = m * a;
    f.head<3>() += lambda[0] * a.head<3>();
    f.segment<3>(3) += lambda[1] * a.tail<3>();
    f[6] = 0.5 * (a.head<3>().squaredNorm() - 1);
    f[7] = 0.5 * (a.tail<3>().squaredNorm() - 1);
    const Eigen::Matrix<double, 8, 1> step = j.fullPivLu().solve(-f);
    if (!step.allFinite()) break;
    a += step.head<6>();
    lambda += step.tail<2>();
    if (step.norm() < 1e-15) break;
  }
  a = unit_halves(a);
  // A saddle of the Lagrangian would only be reached from a far start; keep the better one.
  return a.allFinite() && a.dot(m * a) <= start.dot(m * start) ? a : start;
}

// The nearest pair of orthonormal rows (polar factor of the 2x3 matrix they form).
Eigen::Matrix<double, 2, 3> orthonormal_rows(const Eigen::Matrix<double, 2, 3>& rows) {
  const Eigen::JacobiSVD<Eigen::Matrix<double, 2, 3>> svd(rows, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().leftCols<2>().transpose();
}

// Eqs. 60–63 for t_z and f, with both the u and the v equation of every point (the seed uses
// the u one alone): (u - cx)·t_z - f·x_t = -(u - cx)·(r_z·p), and alike for v with y_t.
Eigen::Vector2d solve_tz_focal(const std::vector<ThermalCorrespondence>& points, const Mat3& r, const Vec3& t,
                               const Vec2& pp) {
  Eigen::MatrixXd g(2 * points.size(), 2);
  Eigen::VectorXd b(2 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 q = r * points[i].stereo;
    const Vec2 d = points[i].pixel - pp;
    g.row(2 * i) << d.x(), -(q.x() + t.x());
    g.row(2 * i + 1) << d.y(), -(q.y() + t.y());
    b[2 * i] = -d.x() * q.z();
    b[2 * i + 1] = -d.y() * q.z();
  }
  return g.colPivHouseholderQr().solve(b);
}

void require_in_front_of_thermal(const std::vector<ThermalCorrespondence>& points, const Pose& pose) {
  std::size_t behind = 0;
  for (const auto& c : points) behind += pose.apply(c.stereo).z() <= 0;
  require(behind == 0, "stereo-thermal calibration: " + std::to_string(behind) + " of " +
                           std::to_string(points.size()) +
                           " points fall behind the thermal camera in the best fit: the pixels do not match the "
                           "points (a mirrored image or mixed-up correspondences)");
}

// ---- Levenberg–Marquardt --------------------------------------------------------------------

Eigen::VectorXd residuals(const std::vector<ThermalCorrespondence>& points, const ThermalRegistration& r) {
  Eigen::VectorXd e(2 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 p = r.to_thermal.apply(points[i].stereo);
    e.segment<2>(2 * i) = r.focal * p.head<2>() / p.z() + r.principal_point - points[i].pixel;
  }
  return e;
}

bool all_in_front(const std::vector<ThermalCorrespondence>& points, const Pose& pose) {
  return std::all_of(points.begin(), points.end(), [&](const auto& c) { return pose.apply(c.stereo).z() > 0; });
}

// Columns: the rotation as a left-multiplied axis-angle increment (R <- exp([w]x)·R), t, f, and
// cx, cy when they are refined.
Eigen::MatrixXd jacobian(const std::vector<ThermalCorrespondence>& points, const ThermalRegistration& r, int params) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(2 * points.size(), params);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 q = r.to_thermal.rotation * points[i].stereo;
    const Vec3 p = q + r.to_thermal.translation;
    Eigen::Matrix<double, 2, 3> dp;
    dp << r.focal / p.z(), 0, -r.focal * p.x() / (p.z() * p.z()), 0, r.focal / p.z(), -r.focal * p.y() / (p.z() * p.z());
    Mat3 skew;
    skew << 0, -q.z(), q.y(), q.z(), 0, -q.x(), -q.y(), q.x(), 0;
    j.block<2, 3>(2 * i, 0) = -dp * skew;
    j.block<2, 3>(2 * i, 3) = dp;
    j.block<2, 1>(2 * i, 6) = p.head<2>() / p.z();
    if (params == 9) j.block<2, 2>(2 * i, 7).setIdentity();
  }
  return j;
}

ThermalRegistration stepped(const ThermalRegistration& r, const Eigen::VectorXd& d) {
  ThermalRegistration n = r;
  const double angle = d.head<3>().norm();
  if (angle > 0)
    n.to_thermal.rotation = Eigen::AngleAxisd(angle, d.head<3>() / angle).toRotationMatrix() * r.to_thermal.rotation;
  n.to_thermal.translation += d.segment<3>(3);
  n.focal += d[6];
  if (d.size() == 9) n.principal_point += d.tail<2>();
  return n;
}

// ---- the principal point from a DLT camera --------------------------------------------------

// Hartley's normalisation: centroid to the origin, mean distance sqrt(dim).
template <int N>
Eigen::Matrix<double, N + 1, N + 1> normalising(const std::vector<Eigen::Matrix<double, N, 1>>& xs) {
  Eigen::Matrix<double, N, 1> c = Eigen::Matrix<double, N, 1>::Zero();
  for (const auto& x : xs) c += x;
  c /= static_cast<double>(xs.size());
  double mean = 0;
  for (const auto& x : xs) mean += (x - c).norm();
  mean /= static_cast<double>(xs.size());
  const double s = std::sqrt(static_cast<double>(N)) / std::max(mean, 1e-12);
  Eigen::Matrix<double, N + 1, N + 1> t = Eigen::Matrix<double, N + 1, N + 1>::Identity() * s;
  t(N, N) = 1;
  t.template topRightCorner<N, 1>() = -s * c;
  return t;
}

Eigen::Matrix<double, 3, 4> dlt_camera(const std::vector<ThermalCorrespondence>& points) {
  std::vector<Vec3> xs;
  std::vector<Vec2> us;
  for (const auto& c : points) xs.push_back(c.stereo), us.push_back(c.pixel);
  const Eigen::Matrix4d t3 = normalising<3>(xs);
  const Mat3 t2 = normalising<2>(us);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * points.size(), 12);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector4d x = t3 * xs[i].homogeneous();
    const Vec3 u = t2 * us[i].homogeneous();
    a.block<1, 4>(2 * i, 0) = x.transpose();
    a.block<1, 4>(2 * i, 8) = -u.x() * x.transpose();
    a.block<1, 4>(2 * i + 1, 4) = x.transpose();
    a.block<1, 4>(2 * i + 1, 8) = -u.y() * x.transpose();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 12, 1> v = svd.matrixV().col(11);
  Eigen::Matrix<double, 3, 4> p;
  for (int r = 0; r < 3; ++r) p.row(r) = v.segment<4>(4 * r).transpose();
  return t2.inverse() * p * t3;
}

}  // namespace

void check_thermal_correspondences(const std::vector<ThermalCorrespondence>& points) {
  require(points.size() >= static_cast<std::size_t>(kMinThermalCorrespondences),
          "stereo-thermal calibration: " + std::to_string(points.size()) + " correspondences, at least " +
              std::to_string(kMinThermalCorrespondences) + " needed");
  for (std::size_t i = 0; i < points.size(); ++i) {
    require(finite(points[i]), "stereo-thermal calibration: " + point_name(i) + " has a value that is not finite");
    require(points[i].stereo.z() > 0, "stereo-thermal calibration: " + point_name(i) +
                                          " is behind the stereo camera (z = " + std::to_string(points[i].stereo.z()) +
                                          " m, must be > 0)");
  }
  const Vec3 s = spread(points);
  require(s[0] > 0 && s[2] > kCoplanarRatio * s[0],
          "stereo-thermal calibration: degenerate input: the points lie in one plane (or on a line); show the "
          "target in several poses at different depths");
}

ThermalRegistration calibrate_stereo_thermal_linear(const std::vector<ThermalCorrespondence>& points,
                                                    const Eigen::Vector2d& principal_point) {
  check_thermal_correspondences(points);
  require(principal_point.allFinite(), "stereo-thermal calibration: the principal point is not finite");
  double scale = 0;
  for (const auto& c : points) scale += (c.pixel - principal_point).squaredNorm();
  scale = std::sqrt(scale / static_cast<double>(points.size()));
  require(scale > 0, "stereo-thermal calibration: degenerate input: every thermal pixel is the principal point");
  const ReducedProblem problem = reduce(normal_matrix(points, principal_point, scale));
  const Vec6 a = minimise_on_unit_rows(problem.m);
  Eigen::Matrix<double, 2, 3> rows;
  rows << a.tail<3>().transpose(), a.head<3>().transpose();  // our x row, y row
  rows = orthonormal_rows(rows);
  Mat3 r;
  r.row(0) = rows.row(0);
  r.row(1) = rows.row(1);
  r.row(2) = rows.row(0).cross(rows.row(1));  // right-handed: det R = +1
  Vec6 a_ortho;
  a_ortho << r.row(1).transpose(), r.row(0).transpose();
  const Eigen::Vector2d tyx = problem.t_of_rows * a_ortho;
  Vec3 t(tyx[1], tyx[0], 0);
  Eigen::Vector2d tz_f = solve_tz_focal(points, r, t, principal_point);
  // h and -h fit G equally (eq. 50); -h turns the thermal frame 180° about its axis, which only a
  // negative focal length would undo. Points stay in front either way: r_z and t_z do not change.
  if (tz_f[1] < 0) {
    r.topRows<2>() *= -1;
    t.head<2>() *= -1;
    tz_f[1] *= -1;
  }
  t.z() = tz_f[0];
  require(std::isfinite(tz_f[1]) && tz_f[1] > 0,
          "stereo-thermal calibration: degenerate input: no positive focal length fits the correspondences");
  ThermalRegistration out;
  out.to_thermal = {r, t};
  out.focal = tz_f[1];
  out.principal_point = principal_point;
  require_in_front_of_thermal(points, out.to_thermal);
  out.rms_px = thermal_reprojection_rms(points, out);
  return out;
}

ThermalRegistration refine_stereo_thermal(const std::vector<ThermalCorrespondence>& points,
                                          const ThermalRegistration& initial, bool refine_principal_point) {
  check_thermal_correspondences(points);
  require(all_in_front(points, initial.to_thermal) && initial.focal > 0,
          "refine_stereo_thermal initial: points behind the thermal camera or a focal length <= 0");
  const int params = refine_principal_point ? 9 : 7;
  ThermalRegistration r = initial;
  double cost = residuals(points, r).squaredNorm();
  double mu = -1;
  for (int it = 0; it < kMaxLmIterations; ++it) {
    const Eigen::MatrixXd j = jacobian(points, r, params);
    const Eigen::MatrixXd h = j.transpose() * j;
    const Eigen::VectorXd g = j.transpose() * residuals(points, r);
    const Eigen::VectorXd diag = h.diagonal().cwiseMax(1e-12 * h.diagonal().maxCoeff());
    if (mu < 0) mu = 1e-3;
    bool improved = false;
    double decrease = 0;
    while (!improved && mu < 1e16) {
      Eigen::MatrixXd damped = h;
      damped.diagonal() += mu * diag;
      const ThermalRegistration next = stepped(r, damped.ldlt().solve(-g));
      const double next_cost = all_in_front(points, next.to_thermal) && next.focal > 0
                                   ? residuals(points, next).squaredNorm()
                                   : std::numeric_limits<double>::infinity();
      if (next_cost < cost) {
        decrease = cost - next_cost;
        r = next;
        cost = next_cost;
        mu = std::max(mu / 3, 1e-12);
        improved = true;
      } else {
        mu *= 4;
      }
    }
    if (!improved || decrease <= kLmRelativeDecrease * cost) break;
  }
  r.rms_px = thermal_reprojection_rms(points, r);
  return r;
}

Eigen::Vector2d estimate_thermal_principal_point(const std::vector<ThermalCorrespondence>& points) {
  check_thermal_correspondences(points);
  const Eigen::Matrix<double, 3, 4> p = dlt_camera(points);
  // P = K·[R | t]: M = K·R has M·Mᵀ = K·Kᵀ, whose last column is K33·(cx, cy, 1)·K33 (what an RQ
  // decomposition of M would give, without computing R).
  const Vec3 m3 = p.block<1, 3>(2, 0).transpose();
  const double n = m3.squaredNorm();
  require(n > 0 && p.allFinite(), "stereo-thermal calibration: degenerate input: no camera fits the correspondences");
  return {p.block<1, 3>(0, 0).dot(m3) / n, p.block<1, 3>(1, 0).dot(m3) / n};
}

StereoThermalCalibration calibrate_stereo_thermal(const std::vector<ThermalCorrespondence>& points,
                                                  const std::optional<Eigen::Vector2d>& principal_point) {
  StereoThermalCalibration c;
  c.principal_point_given = principal_point.has_value();
  const Eigen::Vector2d pp = principal_point ? *principal_point : estimate_thermal_principal_point(points);
  c.linear = calibrate_stereo_thermal_linear(points, pp);
  c.refined = refine_stereo_thermal(points, c.linear, !c.principal_point_given);
  return c;
}

double thermal_reprojection_rms(const std::vector<ThermalCorrespondence>& points, const ThermalRegistration& r) {
  if (points.empty()) return 0;
  return std::sqrt(residuals(points, r).squaredNorm() / static_cast<double>(points.size()));
}

}  // namespace vkp
