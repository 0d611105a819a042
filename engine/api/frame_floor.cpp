#include "engine/api/frame_floor.h"

#include "engine/core/log.h"

namespace vkp {

namespace {

void warn_about_floor(const std::string& source, FloorOrigin origin) {
  switch (origin) {
    case FloorOrigin::Kept:
      log_message(LogLevel::Warning, source + ": no floor found in this frame; the last floor plane is kept");
      break;
    case FloorOrigin::Mount:
      log_message(LogLevel::Warning,
                  source + ": no floor found in this frame; using the plane of the camera's mount (camera_to_world)");
      break;
    case FloorOrigin::Missing:
      log_message(LogLevel::Warning, source +
                                         ": no floor found in this frame and none known before it; no detections "
                                         "(DetectorParams::floor or the camera's camera_to_world would give one)");
      break;
    default: break;
  }
}

}  // namespace

std::optional<TrackedFloor> FrameFloor::update(const SensorFrame& frame) {
  if (fixed_) return TrackedFloor{*fixed_, FloorOrigin::Given};
  if (!mount_seeded_ && frame.camera.camera_to_world) {
    tracker_.seed(floor_from_camera_to_world(*frame.camera.camera_to_world));
    mount_seeded_ = true;
  }
  const std::optional<TrackedFloor> floor = tracker_.update(*frame.depth);
  warn_about_floor(frame.depth->source, floor ? floor->origin : FloorOrigin::Missing);
  return floor;
}

void FrameFloor::reset() {
  tracker_.reset();
  mount_seeded_ = false;
}

}  // namespace vkp
