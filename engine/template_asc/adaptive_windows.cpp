#include "engine/template_asc/adaptive_windows.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "engine/stereo/stereo_image.h"

namespace vkp::tmpl {

std::optional<TemplateWindow> person_window(const Eigen::Vector3d& foot, const PinholeCamera& camera,
                                            const FloorPlane& floor, const WindowParams& params) {
  const Eigen::Vector3d top = foot + params.person_height_m * floor.normal();
  const Eigen::Vector3d middle = 0.5 * (foot + top);
  const std::optional<Eigen::Vector2d> f = camera.project(foot), t = camera.project(top);
  if (!f || !t || !(middle.z() > 0)) return std::nullopt;
  // Upright in the image: from the head's row to the feet's, centred between them, as wide as
  // the person at the body's middle. A tilted camera leans people off its centre line; the seed's
  // windows stay axis-aligned and so do these.
  const double width = camera.intrinsics().fx * params.person_width_m / middle.z();
  const double centre = 0.5 * (f->x() + t->x());
  const int x0 = std::max(0, static_cast<int>(std::lround(centre - 0.5 * width)));
  const int x1 = std::min(camera.width(), static_cast<int>(std::lround(centre + 0.5 * width)));
  const int y0 = std::max(0, static_cast<int>(std::lround(std::min(f->y(), t->y()))));
  const int y1 = std::min(camera.height(), static_cast<int>(std::lround(std::max(f->y(), t->y()))));
  if (x1 - x0 < 2 || y1 - y0 < 2) return std::nullopt;
  return TemplateWindow{x0, y0, x1 - x0, y1 - y0};
}

std::vector<ScanWindow> foreground_windows(const DisparityMap& disparity, const GrayImage& foreground,
                                           const StereoRig& rig, const FloorPlane& floor, const WindowParams& params) {
  std::vector<ScanWindow> out;
  std::set<std::tuple<int, int, int, int>> seen;
  const PinholeCamera& camera = rig.left;
  const int step = params.stride_px;
  for (int y = 0; y < disparity.shape.height; y += step)
    for (int x = 0; x < disparity.shape.width; x += step) {
      const uint16_t d16 = disparity.at(x, y);
      if (d16 == 0 || foreground.at(x, y) == 0) continue;
      const double z = rig.depth_from_disparity(static_cast<double>(d16) / kDisparityScale);
      const Eigen::Vector3d foot = floor.project(camera.back_project(x, y, z));
      if (foot.norm() > params.max_range_m) continue;
      const std::optional<TemplateWindow> box = person_window(foot, camera, floor, params);
      if (!box || box->h < params.min_height_px) continue;
      if (!seen.insert({box->x, box->y, box->w, box->h}).second) continue;
      out.push_back({*box, foot, true});
    }
  return out;
}

std::pair<int, int> full_scan_heights(const PinholeCamera& camera, const FloorPlane& floor, const WindowParams& params) {
  int lo = camera.height(), hi = 0;
  // The person windows standing on the floor seen along the image's rows, at three columns.
  for (int v = 0; v < camera.height(); v += 8)
    for (const double u : {0.0, 0.5 * camera.width(), camera.width() - 1.0}) {
      const std::optional<Eigen::Vector3d> foot = floor_point_at(u, v, camera, floor);
      if (!foot || foot->norm() > params.max_range_m) continue;
      const std::optional<TemplateWindow> w = person_window(*foot, camera, floor, params);
      if (!w) continue;
      lo = std::min(lo, w->h);
      hi = std::max(hi, w->h);
    }
  lo = std::max(lo, params.min_height_px);
  return {lo, std::max(lo, hi)};
}

std::vector<ScanWindow> full_scan_windows(const PinholeCamera& camera, const FloorPlane& floor,
                                          const WindowParams& params) {
  std::vector<ScanWindow> out;
  const auto [lo, hi] = full_scan_heights(camera, floor, params);
  const double aspect = params.person_width_m / params.person_height_m;
  for (double h = lo; h <= hi * 1.2 && h <= camera.height(); h *= 1.2) {
    const int wh = static_cast<int>(std::lround(h));
    const int ww = std::max(2, static_cast<int>(std::lround(h * aspect)));
    if (ww > camera.width()) break;
    const int sx = std::max(2, ww / 4), sy = std::max(2, wh / 8);
    for (int y = 0; y + wh <= camera.height(); y += sy)
      for (int x = 0; x + ww <= camera.width(); x += sx)
        out.push_back({{x, y, ww, wh}, Eigen::Vector3d::Zero(), false});
  }
  return out;
}

std::optional<Eigen::Vector3d> floor_point_at(double u, double v, const PinholeCamera& camera, const FloorPlane& floor) {
  const Eigen::Vector3d ray = camera.back_project(u, v, 1.0);
  const double along = floor.normal().dot(ray);
  if (!(along < -1e-9)) return std::nullopt;  // the ray must go down towards the floor
  const double t = -floor.camera_height() / along;
  return t > 0 ? std::optional<Eigen::Vector3d>(t * ray) : std::nullopt;
}

}  // namespace vkp::tmpl

namespace vkp::tmpl {

GrayImage decimated(const GrayImage& image, int factor) {
  if (factor == 1) return image;
  require(image.shape.width >= factor && image.shape.height >= factor,
          "template detector: a " + std::to_string(image.shape.width) + "x" + std::to_string(image.shape.height) +
              " view is too small to scan at 1/" + std::to_string(factor) + " of its resolution");
  cv::Mat small;
  cv::resize(as_mat(image), small, cv::Size(image.shape.width / factor, image.shape.height / factor), 0, 0,
             cv::INTER_AREA);
  return to_gray_image(small);
}

StereoPair decimated(const StereoPair& views, int factor) {
  return {decimated(views.left, factor), decimated(views.right, factor)};
}

StereoRig decimated(const StereoRig& rig, int factor) {
  if (factor == 1) return rig;
  const Intrinsics& k = rig.left.intrinsics();
  const double f = factor;
  // Pixel centres: full-resolution pixel x covers [x, x+1), so centre c maps to (c + 0.5) / f - 0.5.
  const Intrinsics small{k.fx / f, k.fy / f, (k.cx + 0.5) / f - 0.5, (k.cy + 0.5) / f - 0.5, k.width / factor,
                         k.height / factor};
  return {PinholeCamera(small), rig.baseline_m};
}

}  // namespace vkp::tmpl
