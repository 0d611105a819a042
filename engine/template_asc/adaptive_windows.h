// Where seed 000 looks (METHODS.md A.2): one window per foreground pixel (on a stride), sized as
// the image of a person of the model's height and width standing upright on the floor at the
// pixel's measured 3D point; or, for comparison, the full multi-scale scan over the image.
#pragma once
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "engine/kernels/template_layout.h"
#include "engine/template_asc/template_model.h"

namespace vkp::tmpl {

struct ScanWindow {
  TemplateWindow box;
  Eigen::Vector3d floor_point = Eigen::Vector3d::Zero();  // where the person would stand (camera frame)
  bool from_foreground = true;                             // false: a full-scan window (no 3D point)
};

// The image box of a person of the window size standing at floor point `foot` (camera frame):
// rows from the head (person_height_m up the floor normal) to the feet, person_width_m wide at
// the depth of the body's middle, centred between head and feet; nullopt when either is behind
// the camera or the box misses the image. The box is clipped to the image.
std::optional<TemplateWindow> person_window(const Eigen::Vector3d& foot, const PinholeCamera& camera,
                                            const FloorPlane& floor, const WindowParams& params);

// Every stride-th foreground pixel (column and row multiples of stride_px) with a disparity:
// its 3D point from the rig, moved down the floor normal onto the floor, and the person window
// there. Windows shorter than min_height_px, standing farther than max_range_m from the camera,
// or identical to one already taken are skipped.
std::vector<ScanWindow> foreground_windows(const DisparityMap& disparity, const GrayImage& foreground,
                                           const StereoRig& rig, const FloorPlane& floor, const WindowParams& params);

// The range of person-window heights the floor in view gives (a person standing on any floor
// point the image sees within max_range_m of the camera, the window clipped to the image), at
// least min_height_px.
std::pair<int, int> full_scan_heights(const PinholeCamera& camera, const FloorPlane& floor, const WindowParams& params);

// The full scan, no stereo used: windows of the person's aspect ratio (person_width_m /
// person_height_m), heights over full_scan_heights by factors of 1.2, each scale stepped by an
// quarter of its width and an eighth of its height over the whole image.
std::vector<ScanWindow> full_scan_windows(const PinholeCamera& camera, const FloorPlane& floor,
                                          const WindowParams& params);

// The floor point seen at pixel (u, v): the ray through it met with the floor; nullopt when the
// ray does not descend to the floor in front of the camera.
std::optional<Eigen::Vector3d> floor_point_at(double u, double v, const PinholeCamera& camera, const FloorPlane& floor);

}  // namespace vkp::tmpl

namespace vkp::tmpl {

// The views at 1/factor of their resolution (area averaging), and the rig that sees them: what
// the detector and the trainer work on when the model says so (WindowParams::decimation).
GrayImage decimated(const GrayImage& image, int factor);
StereoPair decimated(const StereoPair& views, int factor);
StereoRig decimated(const StereoRig& rig, int factor);

}  // namespace vkp::tmpl
