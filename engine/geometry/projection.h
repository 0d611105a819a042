// From 3D boxes and detection windows standing on the floor to the image boxes they cover: what
// the 3D raster scan of seed 001 (eqs. 7-8, P = A[R|T]) needs to know which pixels a window
// standing at a floor position reads, with no image pyramid.
#pragma once
#include <array>
#include <optional>

#include <Eigen/Core>

#include <vkpeople/geometry.hpp>

namespace vkp {

// The floor frame: origin on the floor straight below the camera, z up along the plane's normal
// (so a point's z is its height above the floor), y forward (the optical axis's direction along
// the floor; the image's up direction when the camera looks straight down), x = y × z to the
// right. Right-handed, so the pose is a proper rotation. Seed 001's world (x_w, y_w up, z_w)
// is (x, z, y) here. p_camera = floor_to_camera(g).apply(p_floor).
Pose floor_to_camera(const FloorPlane& ground);

// A box whose faces are parallel to the floor frame's axes (metres, floor frame).
struct FloorBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

// The image box of `box`: the bounding box of its projected corners, clipped to the image
// [0, width] x [0, height]. A box that straddles the camera's near plane is cut there first; with
// lens distortion its edges are sampled too, because distorted edges bow outwards. nullopt when
// the box lies wholly behind the near plane or its image misses the picture.
std::optional<ImageBox> project_box(const PinholeCamera& camera, const Pose& floor_to_camera, const FloorBox& box);

// The corners (camera frame) of a flat window width_m x height_m standing on the floor at
// floor_point (camera frame; moved onto the plane first), upright along the plane's normal and
// turned to face the camera: its horizontal normal points at the camera's foot on the floor.
// Order as seen from the camera: bottom-left, bottom-right, top-right, top-left.
std::array<Eigen::Vector3d, 4> window_corners(const FloorPlane& ground, const Eigen::Vector3d& floor_point,
                                              double width_m, double height_m);

// The image box of that window (seed 001: 60 x 180 cm), as project_box clips it.
std::optional<ImageBox> project_window(const PinholeCamera& camera, const FloorPlane& ground,
                                       const Eigen::Vector3d& floor_point, double width_m, double height_m);

}  // namespace vkp
