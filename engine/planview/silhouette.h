// Seed 004's shape extraction (§2.2, eq. 3): a blob's points seen on a vertical plane facing the
// camera, rasterised, and cut to the top C_y metres (head and shoulders) whatever the person's
// height; its outer contour is what the Fourier descriptors describe.
#pragma once
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace vkp::planview {

struct SilhouetteParams {
  double shape_height_m = 0.4;  // C_y of eq. 3: the shape keeps heights above y_max - C_y
  double min_pixel_m = 0.01;    // raster pitch: this, or the points' spacing where that is coarser
  int min_pixels = 30;          // a shape of fewer raster pixels has no contour worth describing
};

struct Silhouette {
  cv::Mat mask;                          // the head-and-shoulder raster (CV_8U, 255 inside), row 0 at the top
  double pixel_m = 0;                    // its pitch
  double top_m = 0;                      // y_max: the height of the shape's top, metres above the floor
  std::vector<Eigen::Vector2d> contour;  // outer contour, metres: (across the plane, height)
  bool valid() const { return !contour.empty(); }
};

// points: (across, height) in metres on the vertical plane; spacing_m: the distance between
// neighbouring readings there (depth / focal length), which sets the raster's pitch and how far
// the gaps between points are closed. Only the largest connected part counts, so a stray reading
// above the head does not move y_max. Invalid (no contour) when too few points or pixels remain.
Silhouette extract_silhouette(const std::vector<Eigen::Vector2d>& points, double spacing_m,
                              const SilhouetteParams& params = {});

}  // namespace vkp::planview
