#include "engine/slices/slice_regions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"

namespace vkp::slices {

double max_region_area(double depth_m, double fx, double fy, const RegionParams& p) {
  const double focal_scale = fx * fy / (p.reference_focal_px * p.reference_focal_px);
  return (p.area_a + p.area_beta) * std::exp(-p.area_decay * depth_m) * focal_scale;
}

bool passes_rules(const Region& r, double fx, double fy, const RegionParams& p) {
  if (r.box.height <= 0 || static_cast<double>(r.box.width) / r.box.height > p.max_aspect) return false;
  if (!(r.top_height_m >= p.min_top_m && r.top_height_m <= p.max_top_m)) return false;
  const double limit = max_region_area(r.mean_depth_m, fx, fy, p);
  return r.area <= limit && r.area >= p.min_area_fraction * limit;
}

cv::Mat pixel_heights(const DepthFrame& depth, const FloorPlane& floor) {
  require(depth.camera.has_value(), depth.source + ": the depth frame has no camera intrinsics");
  const Intrinsics& k = *depth.camera;
  cv::Mat out(depth.height, depth.width, CV_32F);
  const Eigen::Vector3d n = floor.normal();
  for (int v = 0; v < depth.height; ++v) {
    float* row = out.ptr<float>(v);
    const double ny = (v - k.cy) / k.fy;
    for (int u = 0; u < depth.width; ++u) {
      const double z = depth.at(u, v);
      if (!(z > 0) || !std::isfinite(z)) {
        row[u] = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const Eigen::Vector3d p((u - k.cx) / k.fx * z, ny * z, z);
      row[u] = static_cast<float>(n.dot(p) + floor.coeffs[3]);
    }
  }
  return out;
}

namespace {

// The flood fill's mask (one pixel of border, as cv::floodFill wants): 1 where no region may go
// (no code, or at or below the floor cut).
cv::Mat blocked_pixels(const cv::Mat& codes, const cv::Mat& heights, double floor_cut_m) {
  cv::Mat mask(codes.rows + 2, codes.cols + 2, CV_8U, cv::Scalar(1));
  for (int v = 0; v < codes.rows; ++v) {
    const uint8_t* c = codes.ptr<uint8_t>(v);
    const float* h = heights.ptr<float>(v);
    uint8_t* m = mask.ptr<uint8_t>(v + 1) + 1;
    for (int u = 0; u < codes.cols; ++u) m[u] = c[u] != 0 && h[u] > floor_cut_m ? 0 : 1;
  }
  return mask;
}

// The pixel of the contour's slice nearest the centre of its box.
cv::Point seed_of(const cv::Mat& slice_mask, const cv::Rect& box) {
  const cv::Point centre(box.x + box.width / 2, box.y + box.height / 2);
  if (slice_mask.at<uint8_t>(centre) != 0) return centre;
  cv::Point best = centre;
  long long best_d = std::numeric_limits<long long>::max();
  for (int v = box.y; v < box.y + box.height; ++v) {
    const uint8_t* m = slice_mask.ptr<uint8_t>(v);
    for (int u = box.x; u < box.x + box.width; ++u) {
      if (m[u] == 0) continue;
      const long long d = 1LL * (u - centre.x) * (u - centre.x) + 1LL * (v - centre.y) * (v - centre.y);
      if (d < best_d) best_d = d, best = {u, v};
    }
  }
  return best;
}

// The region's statistics from the fill's pixels (marked `label` in fill, which has the border).
Region describe(const DepthFrame& depth, const cv::Mat& fill, const cv::Rect& box, uint8_t label,
                const cv::Mat& heights) {
  Region r;
  r.box = box;
  r.mask = cv::Mat::zeros(box.size(), CV_8U);
  double depth_sum = 0;
  double top = -std::numeric_limits<double>::infinity();
  for (int v = box.y; v < box.y + box.height; ++v) {
    const uint8_t* f = fill.ptr<uint8_t>(v + 1) + 1;
    for (int u = box.x; u < box.x + box.width; ++u) {
      if (f[u] != label) continue;
      const double z = depth.at(u, v);
      r.mask.at<uint8_t>(v - box.y, u - box.x) = 255;
      ++r.area;
      depth_sum += z;
      top = std::max(top, static_cast<double>(heights.at<float>(v, u)));
    }
  }
  if (r.area > 0) {
    r.mean_depth_m = depth_sum / r.area;
    r.top_height_m = top;
  }
  return r;
}

}  // namespace

std::vector<Region> slice_regions(const DepthFrame& depth, const cv::Mat& codes, const cv::Mat& masks, int slices,
                                  const cv::Mat& heights, const RegionParams& p) {
  require(depth.camera.has_value(), depth.source + ": the depth frame has no camera intrinsics");
  require(codes.type() == CV_8U && masks.type() == CV_32S && heights.type() == CV_32F &&
              codes.size() == masks.size() && codes.size() == heights.size(),
          "slice_regions: codes, masks and heights must be images of the frame's size");
  cv::Mat fill = blocked_pixels(codes, heights, p.floor_cut_m);
  const double min_contour = p.min_contour_fraction * static_cast<double>(codes.total());
  // Labels 2..255 in the fill mask: 0 free, 1 blocked.
  constexpr int kFirstLabel = 2, kLastLabel = 255;
  int next_label = kFirstLabel;
  std::vector<Region> out;
  cv::Mat slice_mask(codes.size(), CV_8U);
  for (int s = 0; s < slices && next_label <= kLastLabel; ++s) {
    const int32_t bit = static_cast<int32_t>(1u << s);
    cv::Mat bits;
    cv::bitwise_and(masks, cv::Scalar(bit), bits);
    cv::compare(bits, cv::Scalar(0), slice_mask, cv::CMP_NE);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(slice_mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    for (const auto& contour : contours) {
      if (next_label > kLastLabel) break;
      if (cv::contourArea(contour) < min_contour) continue;
      const cv::Point seed = seed_of(slice_mask, cv::boundingRect(contour));
      if (fill.at<uint8_t>(seed.y + 1, seed.x + 1) != 0) continue;  // taken, or below the floor cut
      cv::Rect box;
      const int flags = 8 | (next_label << 8) | (p.fixed_range ? cv::FLOODFILL_FIXED_RANGE : 0) | cv::FLOODFILL_MASK_ONLY;
      const cv::Scalar diff(p.flood_codes);
      cv::floodFill(codes, fill, seed, cv::Scalar(), &box, diff, diff, flags);
      Region r = describe(depth, fill, box, static_cast<uint8_t>(next_label), heights);
      ++next_label;
      if (r.area == 0) continue;
      r.slice = s;
      r.seed = seed;
      r.kept = passes_rules(r, depth.camera->fx, depth.camera->fy, p);
      out.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace vkp::slices
