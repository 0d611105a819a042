// The floor across a stream of frames from one camera: re-running RANSAC on every frame is
// wasted work while the camera holds still, so the last plane is kept as long as the new frame
// still has about as many points on it as the frame it was found in.
#pragma once
#include <optional>

#include <vkpeople/frames.hpp>
#include "engine/floor/floor_plane_estimator.h"

namespace vkp {

class FloorTracker {
 public:
  // keep_ratio: the plane is kept while the fraction of sampled points on it is at least this
  // share of the fraction it had when estimated. A camera that tilts by 1 deg moves a floor
  // point 2 m away by 3.5 cm, out of the 1.5-2 cm band, so moving the camera drops the fraction
  // far below 0.6 while people walking over a third of the floor do not.
  explicit FloorTracker(FloorPlaneOptions options = {}, double keep_ratio = 0.6);

  // The floor in this frame: the kept plane when it still holds, else a fresh estimate (nullopt,
  // and nothing kept, when none is found).
  std::optional<FloorPlaneEstimate> update(const DepthFrame& frame);

  // Whether the last update kept the previous plane rather than estimating one.
  bool reused() const { return reused_; }
  // Whether the kept plane still holds on these samples.
  bool holds(const DepthSamples& samples) const;
  const std::optional<FloorPlaneEstimate>& current() const { return current_; }
  void reset() { current_.reset(); }

 private:
  FloorPlaneOptions options_;
  double keep_ratio_;
  std::optional<FloorPlaneEstimate> current_;
  bool reused_ = false;
};

}  // namespace vkp
