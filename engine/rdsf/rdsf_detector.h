// The RDSF people detector (seed 001) as a composition of kernels: a 3D raster scan of 60 x 180
// cm windows standing on the floor, their depth histograms from the integral histogram, the
// boosted classifier with occlusion weighting on the backend in the same submission, and a 3D
// mean-shift merge of the positive windows on the host.
#pragma once
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "engine/kernels/backend.h"
#include <vkpeople/geometry.hpp>
#include <vkpeople/frames.hpp>
#include "engine/histograms/depth_histograms.h"
#include <vkpeople/io.hpp>
#include "engine/rdsf/rdsf_model.h"
#include "engine/rdsf/rdsf_window.h"

namespace vkp::rdsf {

struct DetectorOptions {
  double grid_step_m = 0.1;         // floor grid of the raster scan (issue: at most 10 cm)
  double min_range_m = 0.5;         // along the floor from the camera's foot
  double max_range_m = 7.5;         // seed 001: the ToF camera's range
  double min_box_px = 16;           // windows narrower than this in the image are dropped
  double min_inside = 0.6;          // fraction of the classified box that must be in the image
  double min_valid = 0.25;          // fraction of the classified box's pixels with a reading
  // Depth support: at least this fraction of the classified part's 8 x 16 cell centres must read
  // a depth within support_m of the window's own. A window standing where nothing is (on empty
  // floor in front of a person, in the gap before a wall) sees only things at other depths;
  // a person's window sees the person. Dropping those windows before scoring is most of the scan.
  double min_support = 0.1;
  double support_m = 0.45;
  bool occlusion = true;            // seed 001 eq. 11
  int histogram_step = 0;           // the integral histogram's lattice pitch (IntegralHistogramShape::step); 0: the model's
  double bandwidth_m = 0.3;         // seed 001 eq. 12: mean-shift bandwidth
  bool snap_votes = true;           // vote at the measured depth (vote_position.h), not the window's
  // A merged detection whose classified part is hidden by more than this fraction of its pixels
  // with a reading (nearer than the window's depth less the model's occlusion margin) is dropped:
  // what stands there is mostly out of sight, and the classifier was trained on people at least
  // 60% visible (train/rdsf/rdsf_samples.h), so a window that scores high there is scoring the
  // occluder. But people partly hidden by others are also dropped (docs/methods/rdsf.md
  // measures it), so 1, which keeps every detection, is the default.
  double max_occluded = 1.0;
  std::optional<float> min_score;   // report modes above this, not above the model's detection_threshold
};

// One window of the scan: where it stands and what the classifier reads.
struct Window {
  Eigen::Vector3d floor_point;  // camera frame, on the floor plane
  Eigen::Vector3d center;       // camera frame: floor point + normal * window height / 2
  ImageBox box;                 // the whole window's image box (unclipped)
  WindowCells cells;            // the classified part, cut into cells
};

struct FrameResult {
  std::vector<Window> windows;
  std::vector<WindowScore> scores;  // one per window
  std::vector<Eigen::Vector3d> votes;  // one per window: where it voted (its floor point if it did not)
  std::vector<Detection> detections;
  std::vector<KernelTime> kernel_times;
};

class Detector {
 public:
  Detector(Backend& backend, Model model, DetectorOptions options = {});

  // The 3D raster scan for this frame's camera and floor (host; no kernels).
  std::vector<Window> scan(const DepthFrame& frame, const PinholeCamera& camera, const FloorPlane& ground) const;
  // Histograms + scores of `windows` in one submission; returns one score per window.
  std::vector<WindowScore> score(const DepthFrame& frame, const std::vector<Window>& windows,
                                 std::vector<KernelTime>* times = nullptr);
  // score() in two halves, so that host work can run while the device scores: submit_scores
  // starts the submission; after its wait(), read_scores(windows.size()) fetches the scores.
  // The next submit_scores overwrites the device's scores: read them before it.
  PendingFrame submit_scores(const DepthFrame& frame, const std::vector<Window>& windows);
  std::vector<WindowScore> read_scores(size_t count);
  // The host work after scoring: threshold, votes, mean-shift and the people found.
  FrameResult merge(const DepthFrame& frame, const PinholeCamera& camera, const FloorPlane& ground,
                    std::vector<Window> windows, std::vector<WindowScore> scores) const;
  // scan + score + merge: the people in the frame.
  FrameResult detect(const DepthFrame& frame, const PinholeCamera& camera, const FloorPlane& ground);

  // Whether the window passes the depth-support test (DetectorOptions::min_support).
  bool has_depth_support(const DepthFrame& frame, const FloorPlane& ground, const Window& w) const;
  // The fraction of the classified part's pixels with a reading that lie nearer than the
  // window's depth less the occlusion margin (seed 001 eq. 9's occluding pixels); 0 when none read.
  double occluded_fraction(const DepthFrame& frame, const Window& w) const;
  // Where a positive window votes in the mean-shift (vote_position.h).
  Eigen::Vector3d vote_point(const DepthFrame& frame, const FloorPlane& ground, const Window& w) const;

  // Height above the floor of the middle of the classified part (the upper body): where the
  // depth-support test and the vote read the window's own depth.
  double classified_middle() const { return model_.window_height_m * (1.0 - 0.5 * model_.window_top_fraction); }

  const Model& model() const { return model_; }
  const DetectorOptions& options() const { return options_; }

  // The window of a person standing at floor_point (used for training positives too); nullopt
  // when it fails the scan's image tests.
  std::optional<Window> window_at(const DepthFrame& frame, const PinholeCamera& camera, const FloorPlane& ground,
                                  const Eigen::Vector3d& floor_point) const;

 private:
  Backend& backend_;
  Model model_;
  DetectorOptions options_;
  std::unique_ptr<DepthHistograms> histograms_;  // sized on the first frame, reused
  std::unique_ptr<Buffer> weak_;                 // the packed model, uploaded once
  std::unique_ptr<Buffer> windows_, scores_;
  size_t window_capacity_ = 0;
};

// 3D mean-shift (seed 001 eq. 12) over weighted points with the Epanechnikov kernel of radius h:
// the modes, heaviest first, each with the indices of the points that converged to it (a mode
// within h of a heavier one is merged into it).
struct Mode {
  Eigen::Vector3d position;
  std::vector<int> members;
  double mass = 0;  // the sum of the members' weights
};
std::vector<Mode> mean_shift(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& weights,
                             double bandwidth_m);

}  // namespace vkp::rdsf
