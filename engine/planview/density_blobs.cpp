#include "engine/planview/density_blobs.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

namespace vkp::planview {

namespace {

struct GridFrame {
  int columns;
  double cell, x0, z0;
  Eigen::Vector2d centre(int i) const {
    return {x0 + (i % columns + 0.5) * cell, z0 + (i / columns + 0.5) * cell};
  }
};

// Mass, weighted centroid, principal axis and extent of a set of cells.
Blob describe(std::vector<int> cells, const cv::Mat& density, const GridFrame& g) {
  Blob b;
  b.cells = std::move(cells);
  const float* d = density.ptr<float>();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i : b.cells) {
    b.mass_m2 += d[i];
    sum += d[i] * g.centre(i);
  }
  if (b.mass_m2 <= 0) return b;
  b.centroid = sum / b.mass_m2;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i : b.cells) {
    const Eigen::Vector2d r = g.centre(i) - b.centroid;
    cov += d[i] * r * r.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  b.axis = eig.eigenvectors().col(1);  // the larger eigenvalue's
  double lo = 0, hi = 0;
  for (int i : b.cells) {
    const double t = (g.centre(i) - b.centroid).dot(b.axis);
    lo = std::min(lo, t), hi = std::max(hi, t);
  }
  b.width_m = hi - lo + g.cell;
  return b;
}

// Splits a blob at its deepest valley while it is wider than split_width_m.
void split_into(Blob b, const cv::Mat& density, const GridFrame& g, const BlobParams& p, std::vector<Blob>& out) {
  if (b.width_m <= p.split_width_m || b.mass_m2 <= 0) {
    out.push_back(std::move(b));
    return;
  }
  const float* d = density.ptr<float>();
  double lo = 0;
  for (int i : b.cells) lo = std::min(lo, (g.centre(i) - b.centroid).dot(b.axis));
  const auto bin_of = [&](int i) { return static_cast<int>(((g.centre(i) - b.centroid).dot(b.axis) - lo) / g.cell); };
  std::vector<double> profile(static_cast<size_t>(std::ceil(b.width_m / g.cell)) + 1, 0.0);
  for (int i : b.cells) profile[static_cast<size_t>(std::min<int>(bin_of(i), static_cast<int>(profile.size()) - 1))] += d[i];
  const int cut = deepest_valley(profile, p.valley_ratio, std::max(1, static_cast<int>(std::lround(p.min_part_m / g.cell))));
  if (cut < 0) {
    out.push_back(std::move(b));
    return;
  }
  std::vector<int> left, right;
  for (int i : b.cells) (bin_of(i) < cut ? left : right).push_back(i);
  split_into(describe(std::move(left), density, g), density, g, p, out);
  split_into(describe(std::move(right), density, g), density, g, p, out);
}

}  // namespace

int deepest_valley(const std::vector<double>& profile, double valley_ratio, int min_bins) {
  const int n = static_cast<int>(profile.size());
  int best = -1;
  double best_depth = 0;
  // The left part is bins [0, i), the right [i, n): each at least min_bins wide.
  for (int i = std::max(1, min_bins); i <= n - std::max(1, min_bins) && i + 1 < n; ++i) {
    const double v = profile[static_cast<size_t>(i)];
    const double left = *std::max_element(profile.begin(), profile.begin() + i);
    const double right = *std::max_element(profile.begin() + i + 1, profile.end());
    const double lower_peak = std::min(left, right);
    if (lower_peak <= 0 || v > valley_ratio * lower_peak) continue;
    const bool minimum = v <= profile[static_cast<size_t>(i - 1)] && v <= profile[static_cast<size_t>(i + 1)];
    if (!minimum) continue;
    const double depth = 1.0 - v / lower_peak;
    if (depth > best_depth) best = i, best_depth = depth;
  }
  return best;
}

std::vector<Blob> find_blobs(const cv::Mat& density, double cell_m, double x0_m, double z0_m, const BlobParams& params) {
  CV_Assert(density.type() == CV_32F && density.isContinuous());
  cv::Mat smooth;
  cv::GaussianBlur(density, smooth, {3, 3}, 1.0, 1.0, cv::BORDER_CONSTANT);
  const cv::Mat mask = smooth >= params.threshold_m2;
  cv::Mat labels;
  const int n = cv::connectedComponents(mask, labels, 8, CV_32S);
  std::vector<std::vector<int>> cells(static_cast<size_t>(std::max(0, n - 1)));
  const int* l = labels.ptr<int>();
  for (int i = 0; i < density.rows * density.cols; ++i)
    if (l[i] > 0) cells[static_cast<size_t>(l[i] - 1)].push_back(i);
  const GridFrame g{density.cols, cell_m, x0_m, z0_m};
  std::vector<Blob> parts;
  for (auto& c : cells) split_into(describe(std::move(c), density, g), density, g, params, parts);
  std::vector<Blob> out;
  for (auto& b : parts)
    if (b.mass_m2 >= params.min_mass_m2 && b.width_m <= params.max_width_m) out.push_back(std::move(b));
  std::sort(out.begin(), out.end(), [](const Blob& a, const Blob& b) { return a.mass_m2 > b.mass_m2; });
  return out;
}

}  // namespace vkp::planview
