// The public FloorPlane helpers of include/vkpeople/geometry.hpp.
#include <vkpeople/geometry.hpp>

namespace vkp {

const char* to_string(FloorOrigin origin) {
  switch (origin) {
    case FloorOrigin::Given: return "given";
    case FloorOrigin::Estimated: return "estimated";
    case FloorOrigin::Reused: return "reused";
    case FloorOrigin::Kept: return "kept";
    case FloorOrigin::Mount: return "mount";
    case FloorOrigin::Missing: return "missing";
  }
  return "unknown";
}

FloorPlane floor_from_camera_to_world(const Pose& camera_to_world) {
  // World z is up: the up normal in camera coordinates is R^T e_z, the camera's height t_z.
  const Eigen::Vector3d n = camera_to_world.rotation.transpose() * Eigen::Vector3d::UnitZ();
  return FloorPlane{{n.x(), n.y(), n.z(), camera_to_world.translation.z()}};
}

}  // namespace vkp
