#include <vkpeople/io.hpp>

#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/geometry/intrinsics_recovery.h"
#include "engine/core/log.h"
#include "engine/io/file_io.h"

namespace vkp {

namespace {

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// Users run clouds without a camera file all the time; the recovered numbers are said once so
// that a wrong-looking result can be traced to them.
Intrinsics recovered_camera(const OrganizedCloud& cloud) {
  const RecoveredIntrinsics r = recover_intrinsics(cloud);
  char text[160];
  std::snprintf(text, sizeof text, "recovered fx=%.2f fy=%.2f cx=%.2f cy=%.2f from %zu points (rms %.2f px)",
                r.camera.fx, r.camera.fy, r.camera.cx, r.camera.cy, r.points, r.rms_px);
  log_message(LogLevel::Info, cloud.source + " has no camera file; " + text);
  return r.camera;
}

DepthFrame load_pcd(const std::string& path, const std::optional<std::string>& camera_path) {
  const OrganizedCloud cloud = read_pcd(path);
  DepthFrame frame = depth_from_cloud(cloud);
  if (!camera_path) {
    frame.camera = recovered_camera(cloud);
    return frame;
  }
  const Intrinsics k = read_camera_file(*camera_path);
  require_io(k.width == cloud.width && k.height == cloud.height,
          path + ": cloud is " + size_text(cloud.width, cloud.height) + " but camera file " + *camera_path + " is " +
              size_text(k.width, k.height));
  frame.camera = k;
  return frame;
}

}  // namespace

DepthFrame load_depth_frame(const std::string& path, const std::optional<std::string>& camera_path) {
  require_io(file_exists(path), path + ": no such file");
  const std::string ext = lower_extension(path);
  if (ext == ".pcd") return load_pcd(path, camera_path);
  if (ext == ".png") {
    require(camera_path.has_value(), path + ": a depth PNG needs a camera file (camera_path)");
    return read_depth_png(path, read_camera_file(*camera_path));
  }
  throw io_error(path + ": unknown input type '" + ext + "' (expected .pcd or 16-bit depth .png)");
}

}  // namespace vkp
