// Seed 004's shape description (§2.3, eqs. 4-8): a closed contour sampled at N points of equal arc
// length, the distance of each sample from the samples' centroid (the centroid-distance
// signature), its discrete Fourier transform, and the magnitudes of the first N/2 harmonics over
// the DC term's, which do not change when the shape is moved, scaled, or its contour started at
// another point.
#pragma once
#include <vector>

#include <Eigen/Core>

namespace vkp::planview {

// A closed polygon's vertices in order (the last joins the first) -> n points spaced by
// perimeter / n along it (eq. 4), starting at the first vertex. Throws Error when the polygon
// has fewer than 2 distinct points or n < 1.
std::vector<Eigen::Vector2d> sample_equal_arc(const std::vector<Eigen::Vector2d>& polygon, int n);

// r(t) = |s(t) - centroid| with the centroid the mean of the samples (eqs. 5-6).
std::vector<double> centroid_distances(const std::vector<Eigen::Vector2d>& samples);

// f_{k-1} = |FD_k| / |FD_0| for k = 1..N/2, FD_k = (1/N) sum_t r(t) e^{-2 pi i t k / N} (eqs. 7-8);
// N = r.size(). All zeros when the signature is all zeros.
std::vector<double> fourier_magnitudes(const std::vector<double>& r);

// The three above: a polygon's N/2 descriptors (N = 32 in seed 004: 16 features).
std::vector<double> fourier_descriptors(const std::vector<Eigen::Vector2d>& polygon, int n = 32);

}  // namespace vkp::planview
