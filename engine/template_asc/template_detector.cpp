#include "engine/template_asc/template_detector.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/template_asc/window_clusters.h"

namespace vkp::tmpl {

namespace {

void append(std::vector<KernelTime>* out, std::vector<KernelTime> times) {
  if (out != nullptr) out->insert(out->end(), times.begin(), times.end());
}

std::vector<uint8_t> padded(const std::vector<uint8_t>& bytes) {
  std::vector<uint8_t> out(gray_bytes(bytes.size()), 0);
  std::copy(bytes.begin(), bytes.end(), out.begin());
  return out;
}

// The mask as 0/1 (padded to a word), so that its integral image counts foreground pixels.
std::vector<uint8_t> ones_of(const std::vector<uint8_t>& mask) {
  std::vector<uint8_t> out(gray_bytes(mask.size()), 0);
  for (size_t i = 0; i < mask.size(); ++i) out[i] = mask[i] != 0 ? 1 : 0;
  return out;
}

std::vector<float> packed_templates(const Model& m) {
  std::vector<std::array<float, kTemplateFeatureLength>> features;
  for (const PoseTemplate& t : m.templates) features.push_back(t.feature);
  return pack_templates(features);
}

Model validated(Model m) {
  m.validate("template model");
  return m;
}

template <class T>
T median_of(std::vector<T> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

void TemplateKernels::reserve(const ImageShape& shape, size_t windows) {
  if (!(shape == shape_)) {
    const size_t pixels = shape.pixels();
    image_ = backend_.create_buffer(gray_bytes(pixels));
    mask_ = backend_.create_buffer(gray_bytes(pixels));
    vertical_ = backend_.create_buffer(edge_plane_bytes(pixels));
    horizontal_ = backend_.create_buffer(edge_plane_bytes(pixels));
    gradient_integral_ = backend_.create_buffer(integral_image_bytes(shape));
    mask_integral_ = backend_.create_buffer(integral_image_bytes(shape));
    shape_ = shape;
  }
  if (windows > window_capacity_ || !windows_) {
    window_capacity_ = std::max<size_t>({windows, 2 * window_capacity_, 256});
    windows_ = backend_.create_buffer(window_capacity_ * sizeof(TemplateWindow));
    scores_ = backend_.create_buffer(window_capacity_ * sizeof(TemplateScore));
  }
  if (!templates_) {
    templates_ = backend_.create_buffer(template_table_.size() * sizeof(float));
    backend_.upload(*templates_, template_table_.data(), template_table_.size() * sizeof(float));
    codebook_ = backend_.create_buffer(kCodebookWords * 4);
    backend_.upload(*codebook_, codebook_table_.data(), kCodebookWords * 4);
  }
}

std::vector<TemplateScore> TemplateKernels::run(const GrayImage& left, const GrayImage& foreground,
                                                const std::vector<TemplateWindow>& windows,
                                                const TemplateScoreParams& params, bool mask_gradients,
                                                std::vector<KernelTime>* times) {
  require(foreground.shape == left.shape, "template kernels: the foreground mask is not the left view's size");
  reserve(left.shape, windows.size());
  const std::vector<uint8_t> image = padded(left.pixels), mask = ones_of(foreground.pixels);
  {
    Frame frame = backend_.begin_frame();
    backend_.upload(*image_, image.data(), image.size());
    backend_.upload(*mask_, mask.data(), mask.size());
    if (!windows.empty()) backend_.upload(*windows_, windows.data(), windows.size() * sizeof(TemplateWindow));
    backend_.edge_gradients(*image_, mask_gradients ? mask_.get() : nullptr, *vertical_, *horizontal_, left.shape);
    backend_.integral_image(*vertical_, *gradient_integral_, {left.shape, IntegralInput::Plane16});
    backend_.integral_image(*mask_, *mask_integral_, {left.shape, IntegralInput::Gray8});
    backend_.template_scores(*gradient_integral_, *mask_integral_, *horizontal_, *windows_, *templates_, *codebook_,
                             params, *scores_);
    append(times, frame.submit());
  }
  std::vector<TemplateScore> out(windows.size());
  if (!out.empty()) backend_.download(*scores_, out.data(), out.size() * sizeof(TemplateScore));
  return out;
}

bool is_positive(const TemplateScore& s, const Model& m, Classifier c) {
  switch (c) {
    case Classifier::TemplateOnly: return s.best > m.template_only_th;
    case Classifier::AscOnly: return static_cast<int>(s.asc_kinds) >= m.asc.min_kinds;
    case Classifier::Both: break;
  }
  if (s.best > m.th1) return true;
  return s.best > m.th2 && static_cast<int>(s.asc_kinds) >= m.asc.min_kinds;
}

std::pair<float, float> asc_band(const Model& m, Classifier c) {
  switch (c) {
    case Classifier::TemplateOnly: return {2.0f, 2.0f};  // empty: no descriptors
    case Classifier::AscOnly: return {-3.0f, 3.0f};      // every window
    case Classifier::Both: break;
  }
  return {static_cast<float>(m.th2), static_cast<float>(m.th1)};
}

std::optional<Detection> detection_of(const TemplateWindow& box, int windows, const SubtractionResult& stereo,
                                      const StereoRig& rig, const FloorPlane& floor, const WindowParams& params) {
  const PinholeCamera& camera = rig.left;
  std::vector<uint16_t> disparities;
  std::vector<int> rows;
  const cv::Mat& fg = stereo.masks.left.foreground;
  const int x0 = std::max(0, box.x), y0 = std::max(0, box.y);
  const int x1 = std::min(stereo.disparity.shape.width, box.x + box.w);
  const int y1 = std::min(stereo.disparity.shape.height, box.y + box.h);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const uint16_t d = stereo.disparity.at(x, y);
      if (d == 0 || fg.at<uint8_t>(y, x) == 0) continue;
      disparities.push_back(d);
      rows.push_back(y);
    }
  const double u = box.x + 0.5 * box.w;
  Eigen::Vector3d foot;
  double height = params.person_height_m;
  if (!disparities.empty()) {
    const double z = rig.depth_from_disparity(static_cast<double>(median_of(disparities)) / kDisparityScale);
    foot = floor.project(camera.back_project(u, median_of(rows), z));
    height = std::clamp(floor.height_of(camera.back_project(u, box.y, z)), 1.0, 2.2);
  } else {
    const std::optional<Eigen::Vector3d> f = floor_point_at(u, box.y + box.h, camera, floor);
    if (!f) return std::nullopt;
    foot = *f;
  }
  Detection d;
  d.center = foot + 0.5 * height * floor.normal();
  d.height = height;
  d.box = {static_cast<double>(box.x), static_cast<double>(box.y), static_cast<double>(box.w),
           static_cast<double>(box.h)};
  d.score = windows;
  d.method = "template";
  return d;
}

Detector::Detector(Backend& backend, Model model, DetectorOptions options)
    : backend_(backend),
      model_(validated(std::move(model))),
      options_(options),
      kernels_(backend, packed_templates(model_), pack_codebook(model_.codebook)) {
  require(options_.max_disparity >= 4 && options_.max_disparity <= kMaxDisparities,
          "template detector: max_disparity must be 4.." + std::to_string(kMaxDisparities) + ", got " +
              std::to_string(options_.max_disparity));
}

double Detector::detection_threshold() const {
  switch (options_.classifier) {
    case Classifier::TemplateOnly: return model_.template_only_support - 1;
    case Classifier::AscOnly: return model_.asc_only_support - 1;
    case Classifier::Both: break;
  }
  return model_.min_support - 1;
}

void Detector::learn(const StereoPair& background) {
  require(background.left.shape == background.right.shape && background.left.shape.pixels() > 0,
          "template detector: the background views must be two non-empty images of one size");
  const StereoPair small = decimated(background, model_.windows.decimation);
  stereo_ = std::make_unique<SubtractionStereo>(backend_, default_block_match_params(small.left.shape, max_disparity()));
  stereo_->learn(small.left, small.right);
}

int Detector::max_disparity() const {
  return std::max(4, options_.max_disparity / model_.windows.decimation);
}

FrameResult Detector::detect(const StereoPair& full_views, const StereoRig& full_rig, const FloorPlane& floor) {
  require(stereo_ != nullptr, "template detector: no background views learned (learn() first)");
  const int k = model_.windows.decimation;
  const StereoPair views = decimated(full_views, k);
  const StereoRig rig = decimated(full_rig, k);
  FrameResult out;
  out.stereo = stereo_->compute(views.left, views.right);
  out.kernel_times = stereo_->last_times();
  const GrayImage foreground = to_gray_image(out.stereo.masks.left.foreground);
  std::vector<ScanWindow> scan =
      options_.scan == Scan::Foreground
          ? foreground_windows(out.stereo.disparity, foreground, rig, floor, model_.windows)
          : full_scan_windows(rig.left, floor, model_.windows);
  std::vector<TemplateWindow> boxes;
  boxes.reserve(scan.size());
  for (const ScanWindow& w : scan) boxes.push_back(w.box);
  TemplateScoreParams p;
  p.image = views.left.shape;
  p.windows = static_cast<int>(boxes.size());
  p.templates = static_cast<int>(model_.templates.size());
  std::tie(p.asc_low, p.asc_high) = asc_band(model_, options_.classifier);
  p.asc_upper_percent = model_.asc.upper_percent;
  p.asc_step = model_.asc.step_px;
  p.asc_edge = model_.asc.edge;
  const std::vector<TemplateScore> scores =
      kernels_.run(views.left, foreground, boxes, p, model_.mask_gradients && options_.scan == Scan::Foreground,
                   &out.kernel_times);

  std::vector<TemplateWindow> positives;
  out.windows.reserve(scan.size());
  for (size_t i = 0; i < scan.size(); ++i) {
    const bool positive = is_positive(scores[i], model_, options_.classifier);
    out.windows.push_back({scan[i], scores[i], positive});
    if (positive) positives.push_back(boxes[i]);
  }
  const double min_score = options_.min_score.value_or(detection_threshold());
  for (const WindowCluster& c : cluster_windows(positives)) {
    if (!(static_cast<double>(c.members.size()) > min_score)) continue;
    const std::optional<Detection> d =
        detection_of(c.box, static_cast<int>(c.members.size()), out.stereo, rig, floor, model_.windows);
    if (d) out.detections.push_back(*d);
  }
  std::sort(out.detections.begin(), out.detections.end(),
            [](const Detection& a, const Detection& b) { return a.score > b.score; });
  // Boxes back in the views' own pixels.
  if (k != 1) {
    for (Detection& d : out.detections) d.box = {d.box.u * k, d.box.v * k, d.box.w * k, d.box.h * k};
    for (WindowResult& w : out.windows) w.window.box = {w.window.box.x * k, w.window.box.y * k, w.window.box.w * k,
                                                        w.window.box.h * k};
  }
  return out;
}

}  // namespace vkp::tmpl
