#include "engine/stereo_segments/stereo_segmenter.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "engine/stereo/stereo_image.h"

namespace vkp::seg {

namespace {

// Opening then closing, then the largest connected part: the seed's morphological smoothing
// ("erase small isolated regions and fill holes"); the largest part alone, so that a stray blob
// above the head does not become the region's top row (eq. 31's z_top).
cv::Mat clean(const cv::Mat& raw, int open_size, int close_size) {
  cv::Mat m;
  cv::morphologyEx(raw, m, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {open_size, open_size}));
  cv::morphologyEx(m, m, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {close_size, close_size}));
  cv::Mat parts, stats, centres;
  const int n = cv::connectedComponentsWithStats(m, parts, stats, centres, 8, CV_32S);
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
  return best == 0 ? cv::Mat::zeros(raw.size(), CV_8U) : cv::Mat((parts == best));
}

int odd_at_least_3(double v) { return std::max(3, static_cast<int>(std::lround(v)) | 1); }

}  // namespace

std::vector<cv::Point> StereoSegment::image_pixels() const {
  std::vector<cv::Point> out;
  if (mask.empty()) return out;
  cv::findNonZero(mask, out);
  for (cv::Point& p : out) p += roi.tl();
  return out;
}

DisparityFloorCutParams floor_cut_params(const Intrinsics& k, double baseline_m, const FloorPlane& floor,
                                         double min_height_m) {
  require(k.fx > 0 && k.fy > 0 && baseline_m > 0, "floor cut: the rig needs fx, fy and a baseline > 0");
  const Eigen::Vector3d n = floor.normal();
  DisparityFloorCutParams p;
  p.image = {k.width, k.height};
  p.gx = static_cast<float>(n.x() / k.fx);
  p.gy = static_cast<float>(n.y() / k.fy);
  p.g0 = static_cast<float>(n.z() - n.x() * k.cx / k.fx - n.y() * k.cy / k.fy);
  p.fx_baseline_16 = static_cast<float>(16 * k.fx * baseline_m);
  p.height_rhs = static_cast<float>(min_height_m - floor.camera_height());
  return p;
}

StereoSegmenter::StereoSegmenter(Backend& backend, const StereoRig& rig, const SegmenterOptions& options)
    : backend_(backend), rig_(rig), image_{rig.left.width(), rig.left.height()}, options_(options) {
  require(image_.pixels() > 0, "stereo segments: the rig's camera has no size");
  require(options.max_disparity > 1, "SegmenterOptions::max_disparity: must be > 1");
  const size_t bytes = disparity_bytes(image_.pixels());
  disparity_ = backend.create_buffer(bytes);
  cut_ = backend.create_buffer(bytes);
  boxes_ = backend.create_buffer(kMaxSegmentBoxes * sizeof(SegmentBox));
  labels_ = backend.create_buffer(segment_label_bytes(image_.pixels()));
  rest_ = backend.create_buffer(bytes);
}

std::vector<uint16_t> StereoSegmenter::cut_floor(const DisparityMap& d, const FloorPlane& floor,
                                                 std::vector<KernelTime>& times) {
  backend_.upload(*disparity_, d.values.data(), d.values.size() * sizeof(uint16_t));
  Frame f = backend_.begin_frame();
  backend_.disparity_floor_cut(*disparity_,
                               floor_cut_params(rig_.left.intrinsics(), rig_.baseline_m, floor, options_.floor_cut_m),
                               *cut_);
  for (KernelTime& t : f.submit()) times.push_back(std::move(t));
  std::vector<uint16_t> out(d.values.size());
  backend_.download(*cut_, out.data(), out.size() * sizeof(uint16_t));
  return out;
}

std::vector<uint16_t> StereoSegmenter::cut_segments(const std::vector<uint16_t>& disparity,
                                                    const std::vector<SegmentBox>& boxes,
                                                    std::vector<KernelTime>& times) {
  backend_.upload(*disparity_, disparity.data(), disparity.size() * sizeof(uint16_t));
  if (!boxes.empty()) backend_.upload(*boxes_, boxes.data(), boxes.size() * sizeof(SegmentBox));
  Frame f = backend_.begin_frame();
  backend_.disparity_segment_cut(*disparity_, *boxes_, {image_, static_cast<int>(boxes.size())}, *labels_, *rest_);
  for (KernelTime& t : f.submit()) times.push_back(std::move(t));
  std::vector<uint16_t> labels(disparity.size());
  backend_.download(*labels_, labels.data(), labels.size() * sizeof(uint16_t));
  return labels;
}

YdPlaneBuilder& StereoSegmenter::plane_for(const FloorPlane& floor) {
  if (!plane_ || !plane_floor_ || plane_floor_->coeffs != floor.coeffs) {
    const YdParams params = yd_params_from_rig(rig_, floor);
    plane_ = std::make_unique<YdPlaneBuilder>(
        backend_, image_, params, yd_plane_shape(image_.width, options_.max_disparity, options_.bins_per_pixel));
    plane_floor_ = floor;
  }
  return *plane_;
}

StereoSegment StereoSegmenter::finish(const YdSegment& yd, int label, const SegmentedFrame& frame,
                                      const cv::Mat& edges, const FloorPlane& floor) const {
  StereoSegment s;
  s.label = label;
  s.yd = yd;
  s.region = segment_box(yd, plane_->plane());
  const cv::Rect columns(yd.col_lo, 0, yd.col_hi - yd.col_lo + 1, image_.height);
  const cv::Mat labels(image_.height, image_.width, CV_16U, const_cast<uint16_t*>(frame.labels.data()));
  const double wb = frame.params.body_width_px(yd.d_k);
  const cv::Mat cleaned = clean(labels(columns) == label, odd_at_least_3(options_.open_size),
                                odd_at_least_3(options_.close_fraction * wb));
  const cv::Rect box = cv::boundingRect(cleaned);
  s.roi = box + columns.tl();
  s.mask = cleaned(box).clone();
  s.pixels = cv::countNonZero(s.mask);
  s.box = {static_cast<double>(s.roi.x), static_cast<double>(s.roi.y), static_cast<double>(s.roi.width),
           static_cast<double>(s.roi.height)};
  cv::Mat full = cv::Mat::zeros(image_.height, image_.width, CV_8U);
  if (s.pixels > 0) s.mask.copyTo(full(s.roi));
  s.verification = verify_head_shoulder(full, edges, yd.d_k, yd.column, frame.params, options_.verification);
  if (s.pixels == 0) return s;
  // The centre: the region's middle column and row at the depth of d* (the body's front, eq. 28)
  // moved back by half the body's thickness, then set half the region's height above the floor.
  const cv::Moments m = cv::moments(s.mask, true);
  const double u = s.roi.x + m.m10 / m.m00, top = s.roi.y, v = s.roi.y + s.roi.height / 2.0;
  const double z = frame.params.depth_m(yd.d_star) + frame.params.thickness_m / 2;
  s.height = std::max(0.0, floor.height_of(rig_.left.back_project(u, top, z)));
  s.center = floor.project(rig_.left.back_project(u, v, z)) + floor.normal() * (s.height / 2);
  return s;
}

SegmentedFrame StereoSegmenter::run(const DisparityMap& disparity, const GrayImage& left, const FloorPlane& floor) {
  require(disparity.shape == image_ && disparity.values.size() == image_.pixels(),
          "stereo segments: the disparity map is not the rig's image size");
  require(left.shape == image_, "stereo segments: the left view is not the rig's image size");
  SegmentedFrame out;
  out.disparity.shape = image_;
  out.disparity.values = cut_floor(disparity, floor, out.kernel_times);
  YdPlaneBuilder& builder = plane_for(floor);
  out.params = builder.params();
  YdPlane plane = builder.build(out.disparity.values, &out.kernel_times);
  std::vector<YdSegment> found = segment_yd_plane(plane, out.params, options_.segmentation);
  if (found.size() > static_cast<size_t>(kMaxSegmentBoxes)) found.resize(kMaxSegmentBoxes);
  std::vector<SegmentBox> boxes;
  for (const YdSegment& s : found) boxes.push_back(segment_box(s, builder.plane()));
  out.labels = cut_segments(out.disparity.values, boxes, out.kernel_times);
  const cv::Mat edges = canny_edges(as_mat(left), options_.verification);
  for (size_t k = 0; k < found.size(); ++k)
    out.segments.push_back(finish(found[k], static_cast<int>(k) + 1, out, edges, floor));
  return out;
}

}  // namespace vkp::seg
