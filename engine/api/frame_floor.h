// The floor a depth detector's people stand on, frame after frame: the caller's fixed plane, or
// the floor tracker's, seeded once from the camera setup's mount (camera_to_world) where the
// frame has one. Frames whose own depth did not give the floor say where it came from through
// the log callback, one line each.
#pragma once
#include <optional>
#include <string>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "engine/floor/floor_tracker.h"

namespace vkp {

class FrameFloor {
 public:
  explicit FrameFloor(std::optional<FloorPlane> fixed) : fixed_(fixed) {}

  // The frame's floor, or nullopt (FloorOrigin::Missing) when nothing gives one.
  std::optional<TrackedFloor> update(const SensorFrame& frame);
  // Forgets the tracked floor and the mount: for a new stream.
  void reset();

 private:
  std::optional<FloorPlane> fixed_;
  FloorTracker tracker_;
  bool mount_seeded_ = false;
};

}  // namespace vkp
