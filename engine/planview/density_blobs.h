// Seed 004's scene segmentation (§2.1): the weighted density image thresholded into blobs of a
// person's size, and blobs wider than one person (people standing side by side) split along the
// valleys of their density.
#pragma once
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace vkp::planview {

struct BlobParams {
  // A cell belongs to a blob when its density, smoothed over its 3x3 neighbourhood (Gaussian,
  // sigma one cell), is at least this many square metres of surface.
  double threshold_m2 = 0.01;
  double min_mass_m2 = 0.1;    // a blob's surface seen, at least (a person's upper body or more)
  double max_width_m = 1.2;    // wider blobs are not one person (walls, rows of furniture)
  double split_width_m = 0.7;  // a blob wider than this is split at its deepest density valley...
  double valley_ratio = 0.6;   // ...when the valley is below this share of the lower of its peaks
  double min_part_m = 0.2;     // and each side of the cut is at least this wide
};

struct Blob {
  std::vector<int> cells;                              // word indices in the grid
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // density-weighted, floor frame (across, forward), metres
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();     // the direction it is widest in
  double mass_m2 = 0;                                  // sum of its cells' density
  double width_m = 0;                                  // its extent along axis
};

// density: rows x columns CV_32F, square metres per cell; cell (c, r) has its centre at
// (x0 + (c + 0.5) cell, z0 + (r + 0.5) cell). Blobs ordered by mass, largest first.
std::vector<Blob> find_blobs(const cv::Mat& density, double cell_m, double x0_m, double z0_m, const BlobParams& params);

// The cut of a density profile (values along a blob's axis, one per bin) at its deepest valley:
// a local minimum below valley_ratio x the lower of the highest values on its two sides, at least
// min_bins from either end. Returns the bin where the right part starts, or -1 when none
// qualifies.
int deepest_valley(const std::vector<double>& profile, double valley_ratio, int min_bins);

}  // namespace vkp::planview
