#include "engine/stereo/yd_params.h"

#include <cmath>
#include <limits>
#include <string>

#include "engine/core/error.h"

namespace vkp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

double YdParams::depth_m(double d) const { return d > 0 ? k1() / d : kInf; }

DisparityRange YdParams::thickness_range(double d) const {
  if (d <= 0) return {0, 0};
  // eq. 6: d- = 2 k1 d / (2 k1 + dh d), d+ = 2 k1 d / (2 k1 - dh d).
  const double two_k1 = 2 * k1(), dhd = thickness_m * d;
  return {two_k1 * d / (two_k1 + dhd), dhd < two_k1 ? two_k1 * d / (two_k1 - dhd) : kInf};
}

double YdParams::body_width_px(double d) const { return d > 0 ? width_m * d / baseline_m : 0.0; }

double YdParams::row_limit(double d) const {
  if (d <= 0) return cy;  // points at infinity: the horizon of a level camera
  // A point at row z and depth x (camera frame, y down) is at (.., (z - cy) x / fy, x); its height
  // above the floor is n_y (z - cy) x / fy + n_z x + HR (roll term n_x dropped). Solving
  // height = HL for z; n_y < 0 (validated), so rows below that z are lower than HL. For a level
  // camera (n = (0, -1, 0)) this is eq. 5: z_c - (HL - HR) d / B with fy = fx.
  const Eigen::Vector3d n = floor.normal();
  const double x = depth_m(d);
  return cy + (height_limit_m - rig_height_m() - n.z() * x) * fy / (n.y() * x);
}

void YdParams::validate() const {
  auto need = [](bool ok, const std::string& what) { require(ok, "Y-D parameters: " + what); };
  need(fx > 0 && fy > 0 && std::isfinite(fx) && std::isfinite(fy), "focal lengths must be positive");
  need(baseline_m > 0 && std::isfinite(baseline_m), "baseline must be positive");
  need(image_height > 0, "image height must be positive");
  need(std::isfinite(cy), "principal row must be finite");
  need(floor.normal().y() < -0.5,
       "the floor normal must point up in the image (n_y < -0.5, a camera pitched less than 60 degrees), got n_y = " +
           std::to_string(floor.normal().y()));
  need(height_limit_m > 0 && thickness_m > 0 && width_m > 0, "height limit, body thickness and width must be positive");
}

YdParams seed002_yd_params() {
  YdParams p;
  p.baseline_m = 0.09;  // assumed (SVS head); Table 2 gives only k1
  p.fx = p.fy = 31.887 / p.baseline_m;
  p.image_height = 240;
  p.cy = 120;
  p.floor.coeffs = {0, -1, 0, 1.375};  // HR, level camera
  return p;
}

YdParams yd_params_from_rig(const StereoRig& rig, const std::optional<FloorPlane>& floor, double rig_height_m) {
  YdParams p;
  const Intrinsics& k = rig.left.intrinsics();
  p.fx = k.fx;
  p.fy = k.fy;
  p.cy = k.cy;
  p.image_height = k.height;
  p.baseline_m = rig.baseline_m;
  p.floor = floor ? *floor : FloorPlane{{0, -1, 0, rig_height_m}};
  p.validate();
  return p;
}

}  // namespace vkp
