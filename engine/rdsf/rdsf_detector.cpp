#include "engine/rdsf/rdsf_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "engine/core/error.h"
#include "engine/geometry/projection.h"
#include "engine/rdsf/vote_position.h"

namespace vkp::rdsf {

namespace {

// Pixels with a reading, as an integral image, so each window's valid fraction costs 4 reads.
class ValidIntegral {
 public:
  explicit ValidIntegral(const DepthFrame& f) : w_(f.width), h_(f.height), sum_((f.width + 1) * (f.height + 1), 0) {
    for (int y = 0; y < h_; ++y) {
      uint32_t run = 0;
      for (int x = 0; x < w_; ++x) {
        const float z = f.at(x, y);
        run += (z > 0 && std::isfinite(z)) ? 1u : 0u;
        sum_[(y + 1) * (w_ + 1) + x + 1] = sum_[y * (w_ + 1) + x + 1] + run;
      }
    }
  }
  // Fraction of pixels with a reading in the clipped box; 0 for an empty box.
  double fraction(const ImageBox& b) const {
    const int x0 = std::clamp(static_cast<int>(std::round(b.u)), 0, w_);
    const int y0 = std::clamp(static_cast<int>(std::round(b.v)), 0, h_);
    const int x1 = std::clamp(static_cast<int>(std::round(b.u + b.w)), x0, w_);
    const int y1 = std::clamp(static_cast<int>(std::round(b.v + b.h)), y0, h_);
    const double area = static_cast<double>(x1 - x0) * (y1 - y0);
    if (area <= 0) return 0;
    const auto at = [&](int x, int y) { return static_cast<double>(sum_[y * (w_ + 1) + x]); };
    return (at(x1, y1) - at(x1, y0) - at(x0, y1) + at(x0, y0)) / area;
  }

 private:
  int w_, h_;
  std::vector<uint32_t> sum_;
};

ImageBox classified_part(const ImageBox& box, const Model& m) { return {box.u, box.v, box.w, box.h * m.window_top_fraction}; }

// The pixels of a box, its edges truncated and clamped to the frame: [x0, x1) x [y0, y1).
struct PixelSpan {
  int x0, x1, y0, y1;
};
PixelSpan pixels_of(const ImageBox& b, const DepthFrame& f) {
  return {std::clamp(static_cast<int>(b.u), 0, f.width), std::clamp(static_cast<int>(b.u + b.w), 0, f.width),
          std::clamp(static_cast<int>(b.v), 0, f.height), std::clamp(static_cast<int>(b.v + b.h), 0, f.height)};
}

double inside_fraction(const ImageBox& b, int width, int height) {
  const double u0 = std::max(b.u, 0.0), v0 = std::max(b.v, 0.0);
  const double u1 = std::min(b.u + b.w, static_cast<double>(width)), v1 = std::min(b.v + b.h, static_cast<double>(height));
  const double area = b.w * b.h;
  return area > 0 && u1 > u0 && v1 > v0 ? (u1 - u0) * (v1 - v0) / area : 0.0;
}

}  // namespace

Detector::Detector(Backend& backend, Model model, DetectorOptions options)
    : backend_(backend), model_(std::move(model)), options_(options) {
  model_.validate("RDSF model");
  if (options_.histogram_step == 0) options_.histogram_step = model_.histogram_step;
  require(options_.histogram_step >= 1 && options_.histogram_step <= IntegralHistogramShape::kMaxStep,
          "RDSF detector: histogram step must be 0 (the model's) or 1.." +
              std::to_string(IntegralHistogramShape::kMaxStep));
  require(options_.grid_step_m > 0 && options_.max_range_m > options_.min_range_m && options_.bandwidth_m > 0,
          "RDSF detector: grid step, range and bandwidth must be positive");
  require(options_.max_occluded >= 0 && options_.max_occluded <= 1,
          "RDSF detector: max_occluded must be in 0..1");
}

std::optional<Window> Detector::window_at(const DepthFrame& frame, const PinholeCamera& camera,
                                          const FloorPlane& ground, const Eigen::Vector3d& floor_point) const {
  const auto corners = window_corners(ground, floor_point, model_.window_width_m, model_.window_height_m);
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  for (const auto& c : corners) {
    const auto px = camera.project(c);
    if (!px) return std::nullopt;  // part of the window behind the camera
    u0 = std::min(u0, px->x());
    v0 = std::min(v0, px->y());
    u1 = std::max(u1, px->x());
    v1 = std::max(v1, px->y());
  }
  Window w;
  w.floor_point = ground.project(floor_point);
  w.center = w.floor_point + ground.normal() * (0.5 * model_.window_height_m);
  w.box = {u0, v0, u1 - u0, v1 - v0};
  const ImageBox part = classified_part(w.box, model_);
  if (w.box.w < options_.min_box_px || inside_fraction(part, frame.width, frame.height) < options_.min_inside)
    return std::nullopt;
  w.cells = window_cells(w.box, static_cast<float>(w.center.z()), model_);
  return w;
}

std::vector<Window> Detector::scan(const DepthFrame& frame, const PinholeCamera& camera,
                                   const FloorPlane& ground) const {
  const Pose to_camera = floor_to_camera(ground);
  const ValidIntegral valid(frame);
  // Half the horizontal field of view along the floor, generously: the image tests drop the rest.
  const double spread = std::max(camera.intrinsics().cx, camera.width() - camera.intrinsics().cx) /
                        camera.intrinsics().fx;
  std::vector<Window> out;
  const double step = options_.grid_step_m;
  for (double y = options_.min_range_m; y <= options_.max_range_m + 1e-9; y += step) {
    const double half = (y + ground.camera_height()) * spread + model_.window_width_m;
    for (double x = -std::floor(half / step) * step; x <= half + 1e-9; x += step) {
      auto w = window_at(frame, camera, ground, to_camera.apply(Eigen::Vector3d(x, y, 0)));
      if (w && valid.fraction(classified_part(w->box, model_)) >= options_.min_valid &&
          has_depth_support(frame, ground, *w))
        out.push_back(*w);
    }
  }
  return out;
}

std::vector<WindowScore> Detector::score(const DepthFrame& frame, const std::vector<Window>& windows,
                                         std::vector<KernelTime>* times) {
  auto t = submit_scores(frame, windows).wait();
  if (times) *times = std::move(t);
  return read_scores(windows.size());
}

PendingFrame Detector::submit_scores(const DepthFrame& frame, const std::vector<Window>& windows) {
  if (!histograms_ || histograms_->shape().width != frame.width || histograms_->shape().height != frame.height)
    histograms_ = std::make_unique<DepthHistograms>(backend_, frame.width, frame.height, model_.binning,
                                                    options_.histogram_step);
  if (!weak_) {
    const auto packed = pack_weak_classifiers(model_);
    weak_ = backend_.create_buffer(std::max<size_t>(packed.size() * 4, 4));
    if (!packed.empty()) backend_.upload(*weak_, packed.data(), packed.size() * 4);
  }
  if (windows.size() > window_capacity_ || !windows_) {
    window_capacity_ = std::max<size_t>(windows.size(), 256);
    windows_ = backend_.create_buffer(window_capacity_ * sizeof(WindowCells));
    scores_ = backend_.create_buffer(window_capacity_ * sizeof(WindowScore));
  }
  std::vector<WindowCells> cells(windows.size());
  for (size_t i = 0; i < windows.size(); ++i) cells[i] = windows[i].cells;
  Frame recording = backend_.begin_frame();
  histograms_->record(frame);
  if (!cells.empty()) backend_.upload(*windows_, cells.data(), cells.size() * sizeof(WindowCells));
  backend_.rdsf_score(histograms_->integral(), histograms_->shape(), *windows_, *weak_,
                      {static_cast<int>(windows.size()), static_cast<int>(model_.weak.size()), model_.lut_bins,
                       options_.occlusion},
                      *scores_);
  return recording.submit_async();
}

std::vector<WindowScore> Detector::read_scores(size_t count) {
  require(count <= window_capacity_, "RDSF detector: read_scores of more windows than were submitted");
  std::vector<WindowScore> out(count);
  if (!out.empty()) backend_.download(*scores_, out.data(), out.size() * sizeof(WindowScore));
  return out;
}

namespace {

// The person's height: the 95th percentile of the heights above the floor of the pixels in the
// box that lie within 0.3 m of the window's depth; the window's own height when there are none.
double person_height(const DepthFrame& f, const PinholeCamera& camera, const FloorPlane& ground, const Window& w,
                     double fallback) {
  std::vector<double> heights;
  const PixelSpan p = pixels_of(w.box, f);
  for (int y = p.y0; y < p.y1; y += 2)
    for (int x = p.x0; x < p.x1; x += 2) {
      const float z = f.at(x, y);
      if (!(z > 0) || !std::isfinite(z) || std::abs(z - w.center.z()) > 0.3) continue;
      heights.push_back(ground.height_of(camera.back_project(x, y, z)));
    }
  if (heights.size() < 10) return fallback;
  const size_t k = heights.size() * 95 / 100;
  std::nth_element(heights.begin(), heights.begin() + k, heights.end());
  return std::clamp(heights[k], 0.5, 2.5);
}

}  // namespace

bool Detector::has_depth_support(const DepthFrame& frame, const FloorPlane& ground, const Window& w) const {
  const double min_support = options_.min_support;
  if (min_support <= 0) return true;
  const double depth = (w.floor_point + classified_middle() * ground.normal()).z();
  // The test is decided as soon as enough cells agree: most scanned windows that pass do so early.
  const int needed = static_cast<int>(std::ceil(min_support * kCellsX * kCellsY));
  int supported = 0;
  for (int cy = 0; cy < kCellsY; ++cy)
    for (int cx = 0; cx < kCellsX; ++cx) {
      const int x = (w.cells.col[cx] + w.cells.col[cx + 1]) / 2, y = (w.cells.row[cy] + w.cells.row[cy + 1]) / 2;
      if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) continue;
      const float z = frame.at(x, y);
      supported += z > 0 && std::isfinite(z) && std::abs(z - depth) <= options_.support_m;
      if (supported >= needed) return true;
    }
  return false;
}

double Detector::occluded_fraction(const DepthFrame& frame, const Window& w) const {
  const PixelSpan p = pixels_of(classified_part(w.box, model_), frame);
  const double nearer = w.center.z() - model_.occlusion_margin_m;
  int reading = 0, occluding = 0;
  for (int y = p.y0; y < p.y1; y += 2)  // every other pixel: a near window's part holds 50k
    for (int x = p.x0; x < p.x1; x += 2) {
      const float z = frame.at(x, y);
      if (!(z > 0) || !std::isfinite(z)) continue;
      ++reading;
      occluding += z < nearer;
    }
  return reading > 0 ? static_cast<double>(occluding) / reading : 0.0;
}

Eigen::Vector3d Detector::vote_point(const DepthFrame& frame, const FloorPlane& ground, const Window& w) const {
  const double lift = classified_middle();
  const double window_depth = (w.floor_point + lift * ground.normal()).z();
  const auto z = measured_depth(frame, w.box, model_.window_top_fraction, window_depth);
  if (!z) return w.floor_point;
  return floor_point_at_depth(ground, w.floor_point, lift, *z + VoteOptions{}.body_half_depth_m);
}

FrameResult Detector::detect(const DepthFrame& frame, const PinholeCamera& camera, const FloorPlane& ground) {
  std::vector<Window> windows = scan(frame, camera, ground);
  std::vector<KernelTime> times;
  std::vector<WindowScore> scores = score(frame, windows, &times);
  FrameResult r = merge(frame, camera, ground, std::move(windows), std::move(scores));
  r.kernel_times = std::move(times);
  return r;
}

FrameResult Detector::merge(const DepthFrame& frame, const PinholeCamera& camera, const FloorPlane& ground,
                            std::vector<Window> windows, std::vector<WindowScore> scores) const {
  require(windows.size() == scores.size(), "RDSF detector: one score per window expected");
  FrameResult r;
  r.windows = std::move(windows);
  r.scores = std::move(scores);
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  std::vector<int> index;
  r.votes.resize(r.windows.size());
  for (size_t i = 0; i < r.windows.size(); ++i) {
    r.votes[i] = r.windows[i].floor_point;
    if (r.scores[i].rejected || !(r.scores[i].score > model_.threshold)) continue;
    if (options_.snap_votes) r.votes[i] = vote_point(frame, ground, r.windows[i]);
    points.push_back(r.votes[i]);
    weights.push_back(r.scores[i].score - model_.threshold);
    index.push_back(static_cast<int>(i));
  }
  for (const Mode& m : mean_shift(points, weights, options_.bandwidth_m)) {
    // The mode's score is its mass, the sum of its windows' margins over the threshold: a person
    // is seen by many neighbouring windows, a stray false positive by few.
    // Compared as the float it is reported as: the trainer set the threshold on those floats.
    if (!(static_cast<float>(m.mass) > options_.min_score.value_or(model_.detection_threshold))) continue;
    const auto w = window_at(frame, camera, ground, m.position);
    if (!w) continue;  // the mode's own window falls off the image: no box to report
    // A fraction never exceeds 1, so the default gate (1) needs no count.
    if (options_.max_occluded < 1 && occluded_fraction(frame, *w) > options_.max_occluded) continue;
    Detection d;
    d.height = person_height(frame, camera, ground, *w, model_.window_height_m);
    d.center = w->floor_point + ground.normal() * (0.5 * d.height);
    d.box = w->box;
    d.score = static_cast<float>(m.mass);
    d.method = "rdsf";
    r.detections.push_back(d);
  }
  return r;
}

}  // namespace vkp::rdsf
