// The floor across a stream of frames from one camera. Re-running RANSAC on every frame is wasted
// work while the camera holds still, so the last plane is kept as long as the new frame still has
// about as many points on it as the frame it was found in. A frame that shows no floor (a person
// filling the view, a sensor that reads nothing on a dark floor) keeps the last plane rather than
// stopping the stream, and a camera mounted at a known pose starts from the plane of its mount.
#pragma once
#include <optional>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>
#include "engine/floor/floor_plane_estimator.h"

namespace vkp {

struct TrackedFloor {
  FloorPlane plane;
  FloorOrigin origin = FloorOrigin::Estimated;
};

// How far an estimate may lie from the mount's plane and still be the floor: a robot's base
// rocks by a few degrees and its camera mount is measured to a few centimetres, while a table
// top or a wall the estimator might take lies 0.4 m or more, or tens of degrees, away.
struct MountTolerance {
  double angle_deg = 8;
  double height_m = 0.25;
};

class FloorTracker {
 public:
  // keep_ratio: the plane is kept while the fraction of sampled points on it is at least this
  // share of the fraction it had when estimated. A camera that tilts by 1 deg moves a floor
  // point 2 m away by 3.5 cm, out of the 1.5-2 cm band, so moving the camera drops the fraction
  // far below 0.6 while people walking over a third of the floor do not.
  explicit FloorTracker(FloorPlaneOptions options = {}, double keep_ratio = 0.6, MountTolerance mount = {});

  // The plane of the camera's mount, used until a frame shows the floor, and the reference an
  // estimate must agree with (within MountTolerance) to replace it.
  void seed(const FloorPlane& mount_plane);

  // The floor in this frame: the kept plane when it still holds, else a fresh estimate, else
  // (no plane found) the last plane with origin Kept, else nullopt.
  std::optional<TrackedFloor> update(const DepthFrame& frame);

  // Whether the kept plane still holds on these samples.
  bool holds(const DepthSamples& samples) const;
  const std::optional<FloorPlaneEstimate>& current() const { return current_; }
  // Forgets every plane, the mount's too.
  void reset();

 private:
  bool agrees_with_mount(const FloorPlane& plane) const;

  FloorPlaneOptions options_;
  double keep_ratio_;
  MountTolerance mount_tolerance_;
  std::optional<FloorPlane> mount_;
  std::optional<FloorPlaneEstimate> current_;  // the last estimate
};

}  // namespace vkp
