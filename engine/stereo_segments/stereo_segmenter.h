// Seed 002's stereo front end to verified person segments for one rig: the floor removed from the
// disparity map (disparity_floor_cut), the Y-D plane and its scale-adaptive filter
// (YdPlaneBuilder), the segmentation of the filtered plane (segmentation.h), the segments cut out
// of the disparity map (disparity_segment_cut), each region cleaned by morphology and verified by
// its head-shoulder contour (head_shoulder.h). What the stereo-segments detector reports and
// what the thermal fusion (seed 002 sec. 5) projects into the thermal image.
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "engine/kernels/backend.h"
#include "engine/stereo/yd_plane.h"
#include "engine/stereo_segments/head_shoulder.h"
#include "engine/stereo_segments/segmentation.h"

namespace vkp::seg {

struct SegmenterOptions {
  // Disparities whose point lies less than this above the floor are dropped before the plane: the
  // floor under a person would otherwise add to the person's mound, and the floor as a whole
  // to every H_d. 0.12 m keeps a standing person's feet above the cut in view but removes the
  // floor's matches with the matcher's depth noise at 6 m (about 0.1 m across 2 rows).
  double floor_cut_m = 0.12;
  double max_disparity = 64;     // the plane covers [0, max_disparity] px
  int bins_per_pixel = 4;        // docs/methods/scale_adaptive_filter.md: 1/4 px
  int open_size = 3;             // morphology per segment: an opening that erases isolated pixels,
  double close_fraction = 0.08;  // then a closing of this x w_b(d_k) that fills holes (odd, >= 3)
  SegmentationOptions segmentation;
  VerificationOptions verification;
};

// One segment O*_k with what the detector and the fusion need.
struct StereoSegment {
  int label = 0;                // 1 + its index: its value in SegmentedFrame::labels
  YdSegment yd;                 // its place in the Y-D plane (columns, disparity range, d*)
  SegmentBox region;            // the disparity map region it was cut from (eq. 29)
  cv::Rect roi;                 // the cleaned region's bounding box, image pixels
  cv::Mat mask;                 // roi-sized CV_8U, 255 = a pixel of O*_k
  int pixels = 0;               // pixels of the mask
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // body centre, camera frame, metres
  double height = 0;            // of the region's top above the floor, metres
  ImageBox box;                 // = roi
  Verification verification;    // eqs. 31-43
  // The region's pixels (x, y) in image coordinates.
  std::vector<cv::Point> image_pixels() const;
};

struct SegmentedFrame {
  DisparityMap disparity;            // the map after the floor cut, what the plane was built from
  std::vector<uint16_t> labels;      // per pixel, 0 or the label of the segment the cut gave it
  std::vector<StereoSegment> segments;  // near to far (the segmentation's order)
  YdParams params;                   // the rig's body constraints with this frame's floor
  std::vector<KernelTime> kernel_times;
};

// The floor cut's coefficients (engine/kernels/segment_kernels.h) for a left camera, baseline and
// floor: pixels below min_height_m above the floor go.
DisparityFloorCutParams floor_cut_params(const Intrinsics& left, double baseline_m, const FloorPlane& floor,
                                         double min_height_m);

class StereoSegmenter {
 public:
  StereoSegmenter(Backend& backend, const StereoRig& rig, const SegmenterOptions& options = {});

  // disparity: the left view's map (round(16 d)); left: that view (Canny edges for the
  // verification); floor: the floor in the left camera's frame.
  SegmentedFrame run(const DisparityMap& disparity, const GrayImage& left, const FloorPlane& floor);

  const SegmenterOptions& options() const { return options_; }

 private:
  std::vector<uint16_t> cut_floor(const DisparityMap& disparity, const FloorPlane& floor, std::vector<KernelTime>& t);
  std::vector<uint16_t> cut_segments(const std::vector<uint16_t>& disparity, const std::vector<SegmentBox>& boxes,
                                     std::vector<KernelTime>& t);
  YdPlaneBuilder& plane_for(const FloorPlane& floor);
  StereoSegment finish(const YdSegment& yd, int label, const SegmentedFrame& frame, const cv::Mat& edges,
                       const FloorPlane& floor) const;

  Backend& backend_;
  StereoRig rig_;
  ImageShape image_;
  SegmenterOptions options_;
  std::unique_ptr<Buffer> disparity_, cut_, boxes_, labels_, rest_;
  std::unique_ptr<YdPlaneBuilder> plane_;
  std::optional<FloorPlane> plane_floor_;  // the floor plane_'s row limits were made for
};

}  // namespace vkp::seg
