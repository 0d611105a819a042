#include "engine/planview/planview_detector.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/error.h"
#include "engine/planview/fourier_descriptors.h"
#include "engine/planview/plan_view_params.h"

namespace vkp::planview {

namespace {

struct BlobPoints {
  std::vector<Eigen::Vector3d> points;  // floor frame: across, height, forward
  double depth_sum = 0;
  int u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1;
};

// Every reading whose cell belongs to a blob, by blob: one pass over the frame with the kernel's
// own arithmetic (plan_view_cell), so a reading goes to the blob whose cell it was counted in.
std::vector<BlobPoints> points_by_blob(const DepthFrame& depth, const PlanViewParams& p, const std::vector<Blob>& blobs) {
  std::vector<int> owner(p.grid.cells(), -1);
  for (size_t b = 0; b < blobs.size(); ++b)
    for (int c : blobs[b].cells) owner[static_cast<size_t>(c)] = static_cast<int>(b);
  std::vector<BlobPoints> out(blobs.size());
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float z = depth.at(u, v);
      uint32_t cell, weight;
      if (!plan_view_cell(u, v, z, p, cell, weight) || owner[cell] < 0) continue;
      PlanViewPoint q;
      plan_view_point(u, v, z, p, q);
      BlobPoints& bp = out[static_cast<size_t>(owner[cell])];
      bp.points.emplace_back(q.across, q.height, q.forward);
      bp.depth_sum += z;
      bp.u0 = std::min(bp.u0, u), bp.v0 = std::min(bp.v0, v);
      bp.u1 = std::max(bp.u1, u), bp.v1 = std::max(bp.v1, v);
    }
  }
  return out;
}

// The blob's points on the vertical plane through its centroid that faces the camera: across
// that plane (perpendicular to the line of sight along the floor) and height.
std::vector<Eigen::Vector2d> on_facing_plane(const BlobPoints& bp, const Eigen::Vector2d& centroid) {
  const Eigen::Vector2d sight = centroid.norm() > 1e-9 ? centroid.normalized() : Eigen::Vector2d(0, 1);
  const Eigen::Vector2d across(sight.y(), -sight.x());
  std::vector<Eigen::Vector2d> out;
  out.reserve(bp.points.size());
  for (const auto& q : bp.points) out.emplace_back((Eigen::Vector2d(q.x(), q.z()) - centroid).dot(across), q.y());
  return out;
}

Eigen::Vector3d to_camera(const PlanViewParams& p, const Eigen::Vector3d& floor_frame) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = p.rotation[static_cast<size_t>(i)];
  const Eigen::Vector3d t(p.translation[0], p.translation[1], p.translation[2]);
  return r.transpose() * (floor_frame - t);
}

}  // namespace

std::vector<Candidate> candidates_of(const DepthFrame& depth, const PlanViewParams& params, const cv::Mat& density,
                                     const Model& model, bool classify) {
  std::vector<Blob> blobs = find_blobs(density, params.grid.cell_m, params.grid.x0_m, params.grid.z0_m, model.blobs);
  const std::vector<BlobPoints> points = points_by_blob(depth, params, blobs);
  std::vector<Candidate> out;
  out.reserve(blobs.size());
  for (size_t b = 0; b < blobs.size(); ++b) {
    const BlobPoints& bp = points[b];
    if (bp.points.empty()) continue;
    Candidate c;
    c.blob = std::move(blobs[b]);
    c.readings = static_cast<int>(bp.points.size());
    c.box = {static_cast<double>(bp.u0), static_cast<double>(bp.v0), static_cast<double>(bp.u1 - bp.u0 + 1),
             static_cast<double>(bp.v1 - bp.v0 + 1)};
    const double spacing = bp.depth_sum / c.readings * static_cast<double>(params.inv_fx);
    c.silhouette = extract_silhouette(on_facing_plane(bp, c.blob.centroid), spacing, model.silhouette);
    double top = 0;  // the shape's top, or without one the highest reading
    if (!c.silhouette.valid())
      for (const auto& q : bp.points) top = std::max(top, q.y());
    else {
      top = c.silhouette.top_m;
      c.features = fourier_descriptors(c.silhouette.contour, model.contour_samples);
      if (classify) {
        const std::vector<double> x = model.scaled(c.features);
        c.label = model.classify(x);
        c.score = model.person_score(x, &c.person_class);
      }
    }
    c.floor_point = to_camera(params, {c.blob.centroid.x(), 0.0, c.blob.centroid.y()});
    c.center = to_camera(params, {c.blob.centroid.x(), top / 2, c.blob.centroid.y()});
    out.push_back(std::move(c));
  }
  return out;
}

PlanViewParams density_params(const DepthFrame& depth, const FloorPlane& floor, const DensityParams& d) {
  require(depth.camera.has_value(), depth.source + ": the depth frame has no camera intrinsics (DepthFrame::camera)");
  return plan_view_params(*depth.camera, floor, static_cast<float>(d.cell_m), static_cast<float>(d.min_height_m),
                          static_cast<float>(d.max_height_m), static_cast<float>(d.max_depth_m));
}

std::vector<uint32_t> DensityImage::counts(const DepthFrame& depth, const PlanViewParams& params,
                                           std::vector<KernelTime>* times) {
  const size_t pixels = depth.depth_m.size();
  require(pixels == params.image.pixels() && pixels > 0,
          depth.source + ": the depth frame's size does not match its camera (" + std::to_string(depth.width) + "x" +
              std::to_string(depth.height) + ")");
  if (!depth_ || depth_->size() < pixels * 4) depth_ = backend_.create_buffer(pixels * 4);
  if (!density_ || density_->size() < params.grid.bytes()) density_ = backend_.create_buffer(params.grid.bytes());
  backend_.upload(*depth_, depth.depth_m.data(), pixels * 4);
  Frame recording = backend_.begin_frame();
  backend_.plan_view_density(*depth_, params, *density_);
  std::vector<KernelTime> t = recording.submit();
  if (times != nullptr) *times = std::move(t);
  std::vector<uint32_t> out(params.grid.cells());
  backend_.download(*density_, out.data(), params.grid.bytes());
  return out;
}

cv::Mat DensityImage::compute(const DepthFrame& depth, const PlanViewParams& params, std::vector<KernelTime>* times) {
  const std::vector<uint32_t> c = counts(depth, params, times);
  cv::Mat image(params.grid.rows, params.grid.columns, CV_32F);
  float* d = image.ptr<float>();
  for (size_t i = 0; i < c.size(); ++i) d[i] = static_cast<float>(plan_view_area(c[i], params));
  return image;
}

Detector::Detector(Backend& backend, Model model, DetectorOptions options)
    : model_(std::move(model)), options_(options), density_(backend) {
  model_.validate("planview model");
}

FrameResult Detector::detect(const DepthFrame& depth, const FloorPlane& floor) {
  FrameResult r;
  r.params = density_params(depth, floor, model_.density);
  r.density = density_.compute(depth, r.params, &r.kernel_times);
  r.candidates = candidates_of(depth, r.params, r.density, model_, true);
  const double threshold = options_.min_score.value_or(model_.detection_threshold);
  for (const Candidate& c : r.candidates) {
    if (!(c.score > threshold)) continue;
    Detection det;
    det.center = c.center;
    det.height = c.silhouette.top_m;
    det.box = c.box;
    det.score = c.score;
    det.method = "planview";
    det.pose = class_name(c.person_class);
    r.detections.push_back(std::move(det));
  }
  std::sort(r.detections.begin(), r.detections.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
  return r;
}

}  // namespace vkp::planview
