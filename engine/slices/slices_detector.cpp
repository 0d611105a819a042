#include "engine/slices/slices_detector.h"

#include <algorithm>
#include <cmath>
#include <span>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "engine/slices/head_shoulder_template.h"
#include "engine/slices/histogram_slices.h"

namespace vkp::slices {

namespace {

void ensure(Backend& backend, std::unique_ptr<Buffer>& b, size_t bytes) {
  if (!b || b->size() != bytes) b = backend.create_buffer(bytes);
}

void append(std::vector<KernelTime>* out, std::vector<KernelTime> times) {
  if (out != nullptr) out->insert(out->end(), times.begin(), times.end());
}

}  // namespace

std::vector<Detection> suppress_neighbours(std::vector<Detection> best_first, const FloorPlane& floor,
                                           double min_separation_m) {
  std::vector<Detection> kept;
  std::vector<Eigen::Vector3d> kept_at;  // their floor points
  for (Detection& d : best_first) {
    const Eigen::Vector3d at = floor.project(d.center);
    const bool near = std::any_of(kept_at.begin(), kept_at.end(),
                                  [&](const Eigen::Vector3d& k) { return (k - at).norm() < min_separation_m; });
    if (near) continue;
    kept.push_back(std::move(d));
    kept_at.push_back(at);
  }
  return kept;
}

SliceImages SliceKernels::run(const DepthFrame& depth, const SliceParams& params, std::vector<KernelTime>* times) {
  const ImageShape shape{depth.width, depth.height};
  const size_t pixels = shape.pixels();
  require(depth.depth_m.size() == pixels, depth.source + ": the depth frame holds " +
                                              std::to_string(depth.depth_m.size()) + " readings for " +
                                              std::to_string(depth.width) + "x" + std::to_string(depth.height));
  DepthSliceParams p;
  p.image = shape;
  p.near_m = static_cast<float>(params.near_m);
  p.far_m = static_cast<float>(params.far_m);
  ensure(backend_, depth_, pixels * sizeof(float));
  ensure(backend_, codes_, gray_bytes(pixels));
  ensure(backend_, histogram_, kSliceHistogramBytes);
  ensure(backend_, masks_, slice_mask_bytes(pixels));

  SliceImages out;
  {
    Frame frame = backend_.begin_frame();
    backend_.upload(*depth_, depth.depth_m.data(), pixels * sizeof(float));
    backend_.depth_slice_codes(*depth_, *codes_, p);
    backend_.slice_histogram(*codes_, shape, *histogram_);
    append(times, frame.submit());
  }
  out.histogram.resize(kSliceBins);
  backend_.download(*histogram_, out.histogram.data(), kSliceHistogramBytes);
  out.codes = cv::Mat(depth.height, depth.width, CV_8U);
  backend_.download(*codes_, out.codes.data, pixels);

  const double omega = params.omega_fraction * static_cast<double>(pixels);
  out.slices = histogram_slices(out.histogram, omega, params.max_slices, params.over_maxima);
  {
    Frame frame = backend_.begin_frame();
    backend_.slice_masks(*codes_, shape, out.slices, *masks_);
    append(times, frame.submit());
  }
  out.masks = cv::Mat(depth.height, depth.width, CV_32S);
  backend_.download(*masks_, out.masks.data, slice_mask_bytes(pixels));
  return out;
}

namespace {

// The distance map of a region's outer contour over its box grown by `margin` on each side (room
// for the template around it); empty when the region has no contour.
cv::Mat distance_map(const Region& r, int margin) {
  std::vector<std::vector<cv::Point>> contours;
  cv::Mat mask = r.mask.clone();
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return {};
  const auto outer = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  std::vector<cv::Point> contour = *outer;
  for (cv::Point& q : contour) q += cv::Point(margin, margin);
  return contour_distance(contour, r.box.size() + cv::Size(2 * margin, 2 * margin));
}

// Where the fits start, in the region's box.
std::vector<cv::Point2d> fit_starts(const Region& r, const FitParams& fit, double pixels_per_metre) {
  const double head_px = kHeadRadiusM * pixels_per_metre;
  if (!fit.every_peak) return {start_position(r.mask, fit.sections, head_px)};
  const int sections = std::max(fit.sections, static_cast<int>(std::ceil(r.box.width / (fit.section_m * pixels_per_metre))));
  return start_positions(r.mask, sections, head_px);
}

}  // namespace

Candidate fit_region(Region region, const DepthFrame& depth, const FitParams& fit) {
  Candidate c;
  c.region = std::move(region);
  const Region& r = c.region;
  const double ppm = template_pixels_per_metre(r.mean_depth_m, depth.camera->fx, fit);
  c.pixels_per_metre = ppm;
  const int margin = static_cast<int>(std::ceil(0.5 * ppm)) + 2;
  const cv::Mat distance = distance_map(r, margin);
  if (distance.empty()) return c;
  const std::vector<cv::Point2d> points = scaled_outline(ppm);
  RpropParams rp;
  rp.iterations = fit.iterations;
  rp.initial_step = fit.initial_step_m * ppm;
  rp.max_step = fit.max_step_m * ppm;
  const cv::Point2d to_map(margin, margin), to_image(r.box.x - margin, r.box.y - margin);
  for (const cv::Point2d& start : fit_starts(r, fit, ppm)) {
    FitResult f = rprop_fit(distance, points, start + to_map, fit.c_m * ppm, rp);
    f.start += to_image;
    f.position += to_image;
    c.fits.push_back(f);
  }
  std::stable_sort(c.fits.begin(), c.fits.end(), [](const FitResult& a, const FitResult& b) { return a.error < b.error; });
  return c;
}

std::vector<Candidate> candidates_of(const DepthFrame& depth, const FloorPlane& floor, const SliceImages& images,
                                     const Model& model) {
  const cv::Mat heights = pixel_heights(depth, floor);
  std::vector<Region> regions = slice_regions(depth, images.codes, images.masks,
                                              static_cast<int>(images.slices.size()), heights, model.regions);
  std::vector<Candidate> out;
  out.reserve(regions.size());
  for (Region& r : regions) {
    if (r.kept) {
      out.push_back(fit_region(std::move(r), depth, model.fit));
    } else {
      Candidate c;
      c.region = std::move(r);
      out.push_back(std::move(c));
    }
  }
  return out;
}

Detection detection_of(const Candidate& c, const FitResult& fit, const DepthFrame& depth, const FloorPlane& floor) {
  Detection d;
  // The head's centre at the region's depth, its floor point below it, the body's centre half
  // the region's top above that.
  const Eigen::Vector3d head =
      PinholeCamera(*depth.camera).back_project(fit.position.x, fit.position.y, c.region.mean_depth_m);
  const Eigen::Vector3d foot = floor.project(head);
  d.height = c.region.top_height_m;
  d.center = foot + floor.normal() * (d.height / 2);
  const cv::Rect& b = c.region.box;
  d.box = {static_cast<double>(b.x), static_cast<double>(b.y), static_cast<double>(b.width),
           static_cast<double>(b.height)};
  d.score = 1 - fit.error;
  d.method = "slices";
  return d;
}

Detector::Detector(Backend& backend, Model model, DetectorOptions options)
    : model_(std::move(model)), options_(options), kernels_(backend) {
  model_.validate("slices model");
}

FrameResult Detector::detect(const DepthFrame& depth, const FloorPlane& floor) {
  require(depth.camera.has_value(), depth.source + ": the depth frame has no camera intrinsics (DepthFrame::camera)");
  FrameResult r;
  r.images = kernels_.run(depth, model_.slices, &r.kernel_times);
  r.candidates = candidates_of(depth, floor, r.images, model_);
  const double threshold = options_.min_score.value_or(detection_threshold());
  for (const Candidate& c : r.candidates)
    for (const FitResult& f : c.fits)
      if (1 - f.error > threshold) r.detections.push_back(detection_of(c, f, depth, floor));
  std::stable_sort(r.detections.begin(), r.detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  r.detections = suppress_neighbours(std::move(r.detections), floor, model_.min_separation_m);
  std::erase_if(r.detections, [&](const Detection& d) { return d.center.z() > model_.max_distance_m; });
  return r;
}

}  // namespace vkp::slices
