#include "engine/geometry/intrinsics_recovery.h"

#include <cmath>

#include "engine/core/error.h"
#include "engine/geometry/focal_length_check.h"

namespace vkp {

namespace {

// One axis of the fit: pixel coordinate p = f * r + c, r the ray slope (x/z or y/z).
struct AxisFit {
  double f = 0, c = 0, sum_sq_residual = 0;
};

bool valid(const OrganizedCloud& cl, std::size_t i) {
  return std::isfinite(cl.x[i]) && std::isfinite(cl.y[i]) && std::isfinite(cl.z[i]) && cl.z[i] > 0;
}

// Calls use(ratio_x, ratio_y, u, v) for each valid point.
template <typename Use>
void for_each_valid(const OrganizedCloud& cl, Use use) {
  for (int v = 0; v < cl.height; ++v)
    for (int u = 0; u < cl.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * cl.width + u;
      if (valid(cl, i)) {
        const double z = cl.z[i];
        use(cl.x[i] / z, cl.y[i] / z, static_cast<double>(u), static_cast<double>(v));
      }
    }
}

// Two passes: means first, then centred sums, which stay accurate for the large pixel
// coordinates and many points where the one-pass normal equations lose digits.
AxisFit fit_axis(const OrganizedCloud& cl, bool vertical, std::size_t n, const char* name) {
  double mean_r = 0, mean_p = 0;
  for_each_valid(cl, [&](double rx, double ry, double u, double v) {
    mean_r += vertical ? ry : rx;
    mean_p += vertical ? v : u;
  });
  mean_r /= static_cast<double>(n);
  mean_p /= static_cast<double>(n);
  double srr = 0, srp = 0;
  for_each_valid(cl, [&](double rx, double ry, double u, double v) {
    const double dr = (vertical ? ry : rx) - mean_r, dp = (vertical ? v : u) - mean_p;
    srr += dr * dr;
    srp += dr * dp;
  });
  // A ray slope that does not vary (one column of points, or a flattened cloud) fixes no focal length.
  if (!(srr > 1e-12 * static_cast<double>(n)))
    throw Error(cl.source + ": cannot recover intrinsics: " + name + " of the points has no spread");
  AxisFit fit;
  fit.f = srp / srr;
  fit.c = mean_p - fit.f * mean_r;
  for_each_valid(cl, [&](double rx, double ry, double u, double v) {
    const double res = (vertical ? v : u) - (fit.f * (vertical ? ry : rx) + fit.c);
    fit.sum_sq_residual += res * res;
  });
  return fit;
}

std::size_t count_valid(const OrganizedCloud& cl) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < cl.z.size(); ++i) n += valid(cl, i) ? 1 : 0;
  return n;
}

// A real organized cloud reprojects to within a fraction of a pixel (five_people: 0.00 px).
constexpr double kMaxRecoveryRmsPx = 2.0;

}  // namespace

RecoveredIntrinsics recover_intrinsics(const OrganizedCloud& cloud) {
  const std::size_t n = static_cast<std::size_t>(cloud.width) * static_cast<std::size_t>(cloud.height);
  require(cloud.width > 0 && cloud.height > 0 && cloud.x.size() == n && cloud.y.size() == n && cloud.z.size() == n,
          cloud.source + ": cannot recover intrinsics: cloud sizes do not match its width and height");
  RecoveredIntrinsics r;
  r.points = count_valid(cloud);
  require(r.points >= 3, cloud.source + ": cannot recover intrinsics: " + std::to_string(r.points) +
                             " valid points (need at least 3)");
  const AxisFit fu = fit_axis(cloud, false, r.points, "x/z");
  const AxisFit fv = fit_axis(cloud, true, r.points, "y/z");
  // A mirrored or scrambled cloud fits a non-positive focal length, which no camera has.
  require(fu.f > 0 && fv.f > 0, cloud.source + ": cannot recover intrinsics: fitted fx=" + std::to_string(fu.f) +
                                    " fy=" + std::to_string(fv.f) + " (not a pinhole projection)");
  r.camera = Intrinsics{fu.f, fv.f, fu.c, fv.c, cloud.width, cloud.height};
  r.rms_px = std::sqrt((fu.sum_sq_residual + fv.sum_sq_residual) / (2.0 * static_cast<double>(r.points)));
  // A cloud that is not one camera's projection fits badly or to a focal length no camera has.
  require(r.rms_px <= kMaxRecoveryRmsPx, cloud.source + ": cannot recover intrinsics: the points do not fit a pinhole "
                                                          "projection (rms " + std::to_string(r.rms_px) + " px)");
  const std::string why = implausible_focal_length(r.camera);
  require(why.empty(), cloud.source + ": cannot recover intrinsics: " + why);
  return r;
}

}  // namespace vkp
